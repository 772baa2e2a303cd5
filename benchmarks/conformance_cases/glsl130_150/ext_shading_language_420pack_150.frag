// GLSL 1.50 3.3 #extension require with GL_ARB_shading_language_420pack: initializer lists and a binding: valid.
#version 150
#extension GL_ARB_shading_language_420pack : require
layout(binding = 2) uniform sampler2D s;
out vec4 color;
void main() { vec4 a = { 1.0, 0.0, 0.0, 1.0 }; color = a * texture(s, vec2(0.5)); }
