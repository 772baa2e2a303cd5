// GLSL 1.30 4.1.7 "Samplers": samplers can be function parameters: valid.
#version 130
uniform usampler2D tex;
out vec4 color;
uvec4 fetch(usampler2D s) { return texelFetch(s, ivec2(0), 0); }
void main() { color = vec4(fetch(tex)); }
