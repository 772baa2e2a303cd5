// GLSL 1.50 4.3.8.2 "Output Layout Qualifiers": redeclarations that agree are okay; order does not matter: valid.
#version 150
layout(points) in;
layout(points) in;
layout(max_vertices = 60, points) out;
layout(max_vertices = 60) out;
layout(points) out;
void main() { gl_Position = gl_in[0].gl_Position; EmitVertex(); }
