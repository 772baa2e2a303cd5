// GLSL 1.30 4.1.3 "Integers": a literal integer too large for its type is an error: invalid.
#version 130
out vec4 color;
void main() { int i = 4294967296; color = vec4(float(i)); }
