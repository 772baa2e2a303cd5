// GLSL 1.30 6.4 "Jumps": continue is used only in loops: invalid.
#version 130
uniform int mode;
out vec4 color;
void main() { float v = 0.0; switch (mode) { case 0: v = 1.0; continue; default: v = 2.0; } color = vec4(v); }
