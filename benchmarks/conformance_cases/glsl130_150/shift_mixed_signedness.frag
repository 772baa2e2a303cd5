// GLSL 1.30 5.9 "Expressions": for shifts one operand can be signed while the other is unsigned: valid.
#version 130
uniform int i;
uniform uint u;
out vec4 color;
void main() { int a = i << u; uint b = u >> i; color = vec4(float(a) + float(b)); }
