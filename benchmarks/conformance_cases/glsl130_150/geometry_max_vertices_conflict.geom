// GLSL 1.50 4.3.8.2 "Output Layout Qualifiers": layout(max_vertices = 30) out contradicts 60: invalid.
#version 150
layout(triangles) in;
layout(triangle_strip, max_vertices = 60) out;
layout(max_vertices = 30) out;
void main() { gl_Position = gl_in[0].gl_Position; EmitVertex(); }
