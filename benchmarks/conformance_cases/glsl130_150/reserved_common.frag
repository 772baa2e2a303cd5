// GLSL 1.30 3.6 "Keywords": common is reserved; using it is an error: invalid.
#version 130
out vec4 color;
void main() { float common = 1.0; color = vec4(common); }
