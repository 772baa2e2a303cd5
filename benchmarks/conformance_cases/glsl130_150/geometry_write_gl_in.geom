// GLSL 1.50 4.3.4 "Inputs": gl_in is an input and may not be written: invalid.
#version 150
layout(points) in;
layout(points, max_vertices = 1) out;
void main() { gl_in[0].gl_Position = vec4(0.0); gl_Position = vec4(0.0); EmitVertex(); }
