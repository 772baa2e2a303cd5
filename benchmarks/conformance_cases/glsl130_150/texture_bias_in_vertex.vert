// GLSL 1.30 8.7 "Texture Lookup Functions": the bias parameter is not accepted in a vertex shader: invalid.
#version 130
uniform sampler2D s;
void main() { gl_Position = texture(s, vec2(0.5), 1.0); }
