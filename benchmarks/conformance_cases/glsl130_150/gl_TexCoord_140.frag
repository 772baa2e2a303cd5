// GLSL 1.40 1.2 "Changes": gl_TexCoord is removed from the built-in interface (only with ARB_compatibility): invalid.
#version 140
out vec4 color;
void main() { color = gl_TexCoord[0]; }
