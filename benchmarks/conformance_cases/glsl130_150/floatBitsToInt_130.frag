// GLSL 1.30 8.3 "Common Functions": 1.30 has no floatBitsToInt (GLSL 3.30 adds it): invalid.
#version 130
uniform float x;
out vec4 color;
void main() { color = vec4(float(floatBitsToInt(x))); }
