// GLSL 1.30 4.1.9 "Arrays": an array size is an integral constant expression greater than zero: invalid.
#version 130
out vec4 color;
void main() { float a[0]; color = vec4(1.0); }
