// GLSL 1.30 6.4 "Jumps": break can be used only in loops and switch statements: invalid.
#version 130
out vec4 color;
void main() { color = vec4(1.0); break; }
