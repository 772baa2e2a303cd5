// GLSL 1.50 4.3.8.1 "Input Layout Qualifiers": a declared input size contradicting a later layout is an error: invalid.
#version 150
in vec4 color[3];
layout(lines) in;
layout(points, max_vertices = 1) out;
out vec4 fcolor;
void main() { fcolor = color[0]; gl_Position = vec4(0.0); EmitVertex(); }
