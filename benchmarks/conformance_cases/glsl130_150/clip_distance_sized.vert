// GLSL 1.30 7.1 "Vertex Shader Special Variables": gl_ClipDistance sized by redeclaration: valid.
#version 130
out float gl_ClipDistance[4];
uniform int which;
void main() { gl_ClipDistance[which] = 1.0; gl_Position = vec4(0.0); }
