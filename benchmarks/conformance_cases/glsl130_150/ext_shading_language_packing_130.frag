// GLSL 1.30 3.3 #extension require with GL_ARB_shading_language_packing: packUnorm2x16, unpackHalf2x16: valid.
#version 130
#extension GL_ARB_shading_language_packing : require
uniform vec2 v;
out vec4 color;
void main() { uint p = packUnorm2x16(v); color = vec4(unpackHalf2x16(p), float(p), 1.0); }
