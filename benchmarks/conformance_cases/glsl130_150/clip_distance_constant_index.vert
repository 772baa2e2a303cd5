// GLSL 1.30 7.1 "Vertex Shader Special Variables": gl_ClipDistance sized implicitly by constant indices: valid.
#version 130
void main() { gl_ClipDistance[0] = 1.0; gl_ClipDistance[2] = -1.0; gl_Position = vec4(0.0); }
