// GLSL 1.40 1.2 "Changes": built-in vertex shader inputs are removed (only with ARB_compatibility): invalid.
#version 140
void main() { gl_Position = gl_Vertex; }
