// GLSL 1.50 7.1 "Vertex and Geometry Shader Special Variables": gl_Layer is a geometry shader output only: invalid.
#version 150
void main() { gl_Layer = 1; gl_Position = vec4(0.0); }
