// GLSL 1.30 6.4 "Jumps": break exits the innermost loop or switch; continue in a switch in a loop continues the loop: valid.
#version 130
uniform int n;
out vec4 color;
void main() { float v = 0.0; for (int i = 0; i < 4; i++) { switch (i) { case 1: continue; default: v += 1.0; break; } } color = vec4(v); }
