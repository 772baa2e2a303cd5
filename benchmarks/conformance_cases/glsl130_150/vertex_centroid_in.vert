// GLSL 1.50 4.3.4 "Inputs": centroid in on a vertex shader input is an error: invalid.
#version 150
centroid in vec4 p;
void main() { gl_Position = p; }
