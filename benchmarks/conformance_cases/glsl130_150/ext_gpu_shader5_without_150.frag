// GLSL 1.50 8 "Built-in Functions": 1.50 declares no bitfieldExtract (GLSL 4.00 or GL_ARB_gpu_shader5): invalid.
#version 150
uniform int x;
out vec4 color;
void main() { color = vec4(float(bitfieldExtract(x, 2, 3))); }
