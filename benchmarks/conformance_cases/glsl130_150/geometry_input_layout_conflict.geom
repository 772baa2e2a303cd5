// GLSL 1.50 4.3.8.1 "Input Layout Qualifiers": layout(triangles) in after layout(lines) in does not match: invalid.
#version 150
layout(lines) in;
layout(triangles) in;
layout(points, max_vertices = 1) out;
void main() { gl_Position = gl_in[0].gl_Position; EmitVertex(); }
