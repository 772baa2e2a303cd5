// GLSL 1.30 7.4 "Built-In Constants": built-in constants are const: invalid.
#version 130
out vec4 color;
void main() { gl_MaxDrawBuffers = 2; color = vec4(1.0); }
