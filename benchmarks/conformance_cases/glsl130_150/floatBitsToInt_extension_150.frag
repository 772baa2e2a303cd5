// GLSL 1.50 3.3 #extension require with GL_ARB_shader_bit_encoding: floatBitsToInt: valid.
#version 150
#extension GL_ARB_shader_bit_encoding : require
uniform float x;
out vec4 color;
void main() { color = vec4(intBitsToFloat(floatBitsToInt(x))); }
