// GLSL 1.50 7.1 "Vertex and Geometry Shader Special Variables": gl_in is a geometry shader input only: invalid.
#version 150
void main() { gl_Position = gl_in[0].gl_Position; }
