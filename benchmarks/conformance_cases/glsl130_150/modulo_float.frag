// GLSL 1.30 5.9 "Expressions": % takes integer operands only: invalid.
#version 130
uniform float f;
out vec4 color;
void main() { color = vec4(f % 2.0); }
