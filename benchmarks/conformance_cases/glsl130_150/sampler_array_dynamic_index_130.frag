// GLSL 1.30 4.1.7 "Samplers": samplers aggregated into arrays can only be indexed with integral constant expressions: invalid.
#version 130
uniform sampler2D tex[2];
uniform int which;
out vec4 color;
void main() { color = texture(tex[which], vec2(0.5)); }
