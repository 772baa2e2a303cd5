// GLSL 1.30 4.1.9 "Arrays": an array size must be an integral constant expression: invalid.
#version 130
uniform int n;
out vec4 color;
void main() { float a[n]; color = vec4(1.0); }
