// GLSL 1.30 6.1 "Function Definitions": overloads by parameter types: valid.
#version 130
out vec4 color;
float f(float a) { return a; }
float f(int a) { return 2.0; }
float f(uint a) { return 3.0; }
void main() { color = vec4(f(1.0) + f(1) + f(1u)); }
