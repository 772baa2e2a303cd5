// GLSL 1.50 4.1.7 "Samplers": sampler2DMS and texelFetch with a sample index are part of 1.50: valid.
#version 150
uniform sampler2DMS ms;
uniform usampler2DMSArray msa;
out vec4 color;
void main() { color = texelFetch(ms, ivec2(0), 3) + vec4(texelFetch(msa, ivec3(0), 1)) + vec4(textureSize(ms).x); }
