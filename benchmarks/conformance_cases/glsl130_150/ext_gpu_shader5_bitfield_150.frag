// GLSL 1.50 3.3 #extension require with GL_ARB_gpu_shader5: bitfieldExtract, bitCount, findMSB: valid.
#version 150
#extension GL_ARB_gpu_shader5 : require
uniform int x;
out vec4 color;
void main() { int a = bitfieldExtract(x, 2, 3) + bitCount(x) + findMSB(x); color = vec4(float(a)); }
