// GLSL 1.30 8.8 "Fragment Processing Functions": they are only available in fragment shaders: invalid.
#version 130
in vec4 p;
void main() { gl_Position = vec4(dFdx(p.x)); }
