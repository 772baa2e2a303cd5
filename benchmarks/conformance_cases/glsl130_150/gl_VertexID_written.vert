// GLSL 1.30 7.1 "Vertex Shader Special Variables": gl_VertexID is an input, not writable: invalid.
#version 130
void main() { gl_VertexID = 1; gl_Position = vec4(0.0); }
