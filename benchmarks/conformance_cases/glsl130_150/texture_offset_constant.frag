// GLSL 1.30 8.7 "Texture Lookup Functions": textureOffset with a constant offset: valid.
#version 130
uniform sampler2D s;
out vec4 color;
const ivec2 o = ivec2(1, -1);
void main() { color = textureOffset(s, vec2(0.5), o) + texelFetchOffset(s, ivec2(0), 0, ivec2(2)); }
