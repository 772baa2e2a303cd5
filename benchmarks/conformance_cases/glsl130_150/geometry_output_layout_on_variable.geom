// GLSL 1.50 4.3.8.2 "Output Layout Qualifiers": geometry output layouts only on the interface qualifier out, not on a variable: invalid.
#version 150
layout(triangles) in;
layout(points, max_vertices = 1) out vec4 fcolor;
void main() { fcolor = vec4(1.0); gl_Position = vec4(0.0); EmitVertex(); }
