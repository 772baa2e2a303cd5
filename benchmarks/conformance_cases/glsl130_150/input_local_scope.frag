// GLSL 1.30 4.3.4 "Inputs": input variables must be declared at global scope: invalid.
#version 130
out vec4 color;
void main() { in vec2 uv; color = vec4(uv, 0.0, 1.0); }
