// GLSL 1.50 4.1.7 "Samplers": an array of samplers indexed with integral constant expressions: valid.
#version 150
uniform sampler2D tex[2];
const int second = 1;
out vec4 color;
void main() { color = texture(tex[0], vec2(0.5)) + texture(tex[second], vec2(0.5)); }
