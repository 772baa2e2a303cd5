// GLSL 1.50 3.3 #extension require with GL_ARB_gpu_shader_fp64: double and the lf suffix: valid.
#version 150
#extension GL_ARB_gpu_shader_fp64 : require
uniform double scale;
out vec4 color;
void main() { double d = scale * 2.0lf; dvec2 v = dvec2(d); color = vec4(float(v.x)); }
