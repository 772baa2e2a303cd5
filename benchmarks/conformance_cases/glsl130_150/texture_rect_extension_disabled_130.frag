// GLSL 1.30 3.3 "Preprocessor": disable behaves as if the extension were not part of the language; sampler2DRect is reserved: invalid.
#version 130
#extension GL_ARB_texture_rectangle : disable
uniform sampler2DRect r;
out vec4 color;
void main() { color = vec4(1.0); }
