// GLSL 1.50 6.1 "Function Definitions": f(ivec4, vec4) is an error when it converts to two overloads: invalid.
#version 150
out vec4 color;
vec4 f(vec4 a, ivec4 b) { return a; }
vec4 f(ivec4 a, vec4 b) { return b; }
void main() { color = f(vec4(1.0), vec4(2.0)) + f(ivec4(1), ivec4(2)); }
