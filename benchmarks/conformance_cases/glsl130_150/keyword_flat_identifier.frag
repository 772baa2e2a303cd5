// GLSL 1.30 3.6 "Keywords": flat is a keyword: invalid.
#version 130
out vec4 color;
void main() { float flat = 1.0; color = vec4(flat); }
