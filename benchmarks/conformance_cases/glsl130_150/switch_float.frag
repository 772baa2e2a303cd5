// GLSL 1.30 6.2 "Selection": the type of the init-expression must be a scalar integer: invalid.
#version 130
uniform float mode;
out vec4 color;
void main() { switch (mode) { case 1: break; } color = vec4(1.0); }
