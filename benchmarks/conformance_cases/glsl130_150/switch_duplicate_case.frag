// GLSL 1.30 6.2 "Selection": a replicated case constant-expression is an error: invalid.
#version 130
uniform int mode;
out vec4 color;
void main() { float v = 0.0; switch (mode) { case 1: v = 1.0; break; case 2 - 1: v = 2.0; break; } color = vec4(v); }
