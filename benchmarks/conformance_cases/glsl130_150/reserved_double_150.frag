// GLSL 1.50 3.6 "Keywords": double is reserved; using it is an error: invalid.
#version 150
out vec4 color;
void main() { double d; color = vec4(1.0); }
