// GLSL 1.50 5.4 "Constructors": 1.50 has no initializer lists (GLSL 4.20 or GL_ARB_shading_language_420pack): invalid.
#version 150
out vec4 color;
void main() { vec4 a = { 1.0, 0.0, 0.0, 1.0 }; color = a; }
