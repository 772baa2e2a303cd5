// GLSL 1.30 7.3 "Vertex Shader Built-In Inputs": gl_Vertex is deprecated, still declared: valid.
#version 130
void main() { gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex; }
