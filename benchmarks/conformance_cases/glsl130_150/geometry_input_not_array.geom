// GLSL 1.50 4.3.4 "Inputs": each geometry shader input needs to be declared as an array: invalid.
#version 150
layout(triangles) in;
layout(points, max_vertices = 1) out;
in vec4 color;
void main() { gl_Position = color; EmitVertex(); }
