// GLSL 1.50 4.1.3 "Integers": a literal integer too large for its type is an error: invalid.
#version 150
out vec4 color;
void main() { uint u = 0x100000000u; color = vec4(float(u)); }
