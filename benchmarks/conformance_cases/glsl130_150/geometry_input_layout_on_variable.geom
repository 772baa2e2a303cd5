// GLSL 1.50 4.3.8.1 "Input Layout Qualifiers": geometry input layouts only on the interface qualifier in, not on a variable: invalid.
#version 150
layout(triangles) in vec4 color[];
layout(points, max_vertices = 1) out;
void main() { gl_Position = color[0]; EmitVertex(); }
