// GLSL 1.30 4.3.4 "Inputs": interpolation qualifiers on a vertex shader input are an error: invalid.
#version 130
flat in vec4 p;
void main() { gl_Position = p; }
