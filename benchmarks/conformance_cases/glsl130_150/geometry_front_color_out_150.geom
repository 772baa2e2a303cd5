// GLSL 1.50 7.6 "Compatibility Profile Vertex and Fragment Interface": gl_FrontColor is added to the geometry input block only, not declared as a geometry output: invalid.
#version 150 compatibility
layout(points) in;
layout(points, max_vertices = 1) out;
void main() { gl_FrontColor = gl_in[0].gl_FrontColor; gl_Position = gl_in[0].gl_Position; EmitVertex(); }
