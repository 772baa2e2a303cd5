// GLSL 1.40 3.6 "Keywords": 1.40 has no sampler2DMS type (1.50 adds it): invalid.
#version 140
uniform sampler2DMS ms;
out vec4 color;
void main() { color = texelFetch(ms, ivec2(0), 1); }
