// GLSL 1.30 6.2 "Selection": the init-expression of a switch is a scalar integer, uint included: valid.
#version 130
uniform uint mode;
out vec4 color;
void main() { float v = 0.0; switch (mode) { case 1u: v = 1.0; break; default: break; } color = vec4(v); }
