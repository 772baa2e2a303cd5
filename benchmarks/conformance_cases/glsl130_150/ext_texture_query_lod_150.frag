// GLSL 1.50 3.3 #extension require with GL_ARB_texture_query_lod: textureQueryLOD: valid.
#version 150
#extension GL_ARB_texture_query_lod : require
uniform sampler2D s;
out vec4 color;
void main() { vec2 lod = textureQueryLOD(s, vec2(0.5)); color = vec4(lod, 0.0, 1.0); }
