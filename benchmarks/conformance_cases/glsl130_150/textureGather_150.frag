// GLSL 1.50 8.7 "Texture Lookup Functions": 1.50 declares no textureGather (GLSL 4.00 or GL_ARB_texture_gather): invalid.
#version 150
uniform sampler2D s;
out vec4 color;
void main() { color = textureGather(s, vec2(0.5)); }
