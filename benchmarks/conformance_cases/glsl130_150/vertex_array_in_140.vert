// GLSL 1.40 4.3.4 "Inputs": vertex inputs cannot be arrays: invalid.
#version 140
in vec4 p[2];
void main() { gl_Position = p[0] + p[1]; }
