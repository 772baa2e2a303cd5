// GLSL 1.30 5.4.4 "Array Constructors": there must be exactly as many arguments as the array has elements: invalid.
#version 130
out vec4 color;
void main() { float a[3] = float[3](1.0, 2.0); color = vec4(a[0]); }
