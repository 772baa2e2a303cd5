// GLSL 1.40 1.2 "Changes": gl_ClipVertex is removed (only with ARB_compatibility, 7.1.1): invalid.
#version 140
in vec4 p;
void main() { gl_ClipVertex = p; gl_Position = p; }
