// GLSL 1.30 5.9 "Expressions" and 4.1.10: + needs operands of one type after the implicit conversions, and int and uint do not convert to each other: invalid.
#version 130
uniform int i;
uniform uint u;
out vec4 color;
void main() { color = vec4(float(i + u)); }
