// GLSL 1.30 5.1 "Operators": ~ is the bitwise complement of integer operands: valid.
#version 130
uniform uvec4 m;
out vec4 color;
void main() { uvec4 r = ~m ^ (m | 1u); color = vec4(r); }
