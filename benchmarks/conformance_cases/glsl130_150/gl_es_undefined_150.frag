// GLSL 1.50 3.3 "Preprocessor": GL_ES is defined only by the ES language: valid.
#version 150
#ifdef GL_ES
#error GL_ES is not defined by desktop GLSL
#endif
out vec4 color;
void main() { color = vec4(1.0); }
