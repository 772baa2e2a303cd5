// GLSL 1.40 3.3 #extension require with GL_ARB_texture_multisample: sampler2DMS and texelFetch: valid.
#version 140
#extension GL_ARB_texture_multisample : require
uniform sampler2DMS ms;
out vec4 color;
void main() { color = texelFetch(ms, ivec2(0), 1); }
