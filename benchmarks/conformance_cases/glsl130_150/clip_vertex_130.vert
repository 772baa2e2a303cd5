// GLSL 1.30 7.1 "Vertex Shader Special Variables": gl_ClipVertex is deprecated, still declared: valid.
#version 130
in vec4 p;
void main() { gl_ClipVertex = p; gl_Position = p; }
