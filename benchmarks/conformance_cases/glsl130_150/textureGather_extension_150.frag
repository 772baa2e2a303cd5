// GLSL 1.50 3.3 #extension require with GL_ARB_texture_gather: textureGather: valid.
#version 150
#extension GL_ARB_texture_gather : require
uniform sampler2D s;
out vec4 color;
void main() { color = textureGather(s, vec2(0.5)); }
