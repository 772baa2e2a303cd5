// GLSL 1.30 5.9 "Expressions": the fundamental types (signed or unsigned) of the operands of & must match: invalid.
#version 130
uniform int i;
uniform uint u;
out vec4 color;
void main() { color = vec4(float(i & u)); }
