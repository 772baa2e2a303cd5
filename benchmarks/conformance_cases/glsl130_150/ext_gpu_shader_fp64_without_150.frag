// GLSL 1.50 3.6 "Keywords": dvec2 is reserved without GL_ARB_gpu_shader_fp64: invalid.
#version 150
out vec4 color;
void main() { dvec2 v = dvec2(1.0); color = vec4(float(v.x)); }
