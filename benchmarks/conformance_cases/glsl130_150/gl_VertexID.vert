// GLSL 1.30 7.1 "Vertex Shader Special Variables": gl_VertexID is an input of the vertex shader: valid.
#version 130
void main() { gl_Position = vec4(float(gl_VertexID)); }
