// GLSL 1.50 4.3.8.2 "Output Layout Qualifiers": layout(points) out contradicts triangle_strip: invalid.
#version 150
layout(triangles) in;
layout(triangle_strip, max_vertices = 60) out;
layout(points) out;
void main() { gl_Position = gl_in[0].gl_Position; EmitVertex(); }
