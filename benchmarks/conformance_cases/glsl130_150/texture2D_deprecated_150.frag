// GLSL 1.50 8.7 "Texture Lookup Functions": texture2D is deprecated, still declared: valid.
#version 150
uniform sampler2D s;
out vec4 color;
void main() { color = texture2D(s, vec2(0.5)); }
