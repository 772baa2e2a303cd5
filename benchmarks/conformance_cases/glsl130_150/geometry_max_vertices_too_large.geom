// GLSL 1.50 4.3.8.2 "Output Layout Qualifiers": max_vertices greater than gl_MaxGeometryOutputVertices is an error: invalid.
#version 150
layout(triangles) in;
layout(triangle_strip, max_vertices = 100000) out;
void main() { gl_Position = gl_in[0].gl_Position; EmitVertex(); }
