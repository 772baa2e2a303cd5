// GLSL 1.30 6.1.1 "Function Calling Conventions": a const in parameter cannot be written: invalid.
#version 130
out vec4 color;
float twice(const in float x) { x = x * 2.0; return x; }
void main() { color = vec4(twice(1.0)); }
