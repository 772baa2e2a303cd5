// GLSL 1.30 5.9 "Expressions": the bitwise operators take integer operands only: invalid.
#version 130
uniform float f;
out vec4 color;
void main() { color = vec4(f & 1.0); }
