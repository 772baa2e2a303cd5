// GLSL 1.30 4.3.4 "Inputs": it is an error to use attribute in a non-vertex shader: invalid.
#version 130
attribute vec4 a;
out vec4 color;
void main() { color = a; }
