// GLSL 1.30 8.7 "Texture Lookup Functions": explicit-LOD lookups in a vertex shader: valid.
#version 130
uniform sampler2D s;
void main() { gl_Position = textureLod(s, vec2(0.5), 0.0) + texture(s, vec2(0.5)); }
