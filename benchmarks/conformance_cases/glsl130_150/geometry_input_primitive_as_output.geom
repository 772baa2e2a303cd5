// GLSL 1.50 4.3.8.2 "Output Layout Qualifiers": triangles is no output layout qualifier: invalid.
#version 150
layout(points) in;
layout(triangles, max_vertices = 3) out;
void main() { gl_Position = vec4(0.0); EmitVertex(); }
