// GLSL 1.40 3.6 "Keywords": layout is a keyword: invalid.
#version 140
out vec4 color;
void main() { float layout = 1.0; color = vec4(layout); }
