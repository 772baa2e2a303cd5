// GLSL 1.50 4.3.8.1 "Input Layout Qualifiers": an input array size contradicting the layout is an error: invalid.
#version 150
layout(triangles) in;
layout(points, max_vertices = 1) out;
in vec4 color[2];
out vec4 fcolor;
void main() { fcolor = color[0]; gl_Position = vec4(0.0); EmitVertex(); }
