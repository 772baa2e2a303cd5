// GLSL 1.40 7.1 "Vertex Shader Special Variables": gl_InstanceID is an input of the vertex shader: valid.
#version 140
void main() { gl_Position = vec4(float(gl_InstanceID)); }
