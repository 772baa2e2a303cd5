// GLSL 1.50 6.1 "Function Definitions": functions differing only in parameter qualifiers are an error: invalid.
#version 150
out vec4 color;
vec4 f(in vec4 x, out ivec4 y);
vec4 f(in vec4 x, in ivec4 y);
void main() { color = vec4(1.0); }
