// GLSL 1.30 7.1 "Vertex Shader Special Variables": an unsized gl_ClipDistance must be indexed only with integral constant expressions: invalid.
#version 130
uniform int which;
void main() { gl_ClipDistance[which] = 1.0; gl_Position = vec4(0.0); }
