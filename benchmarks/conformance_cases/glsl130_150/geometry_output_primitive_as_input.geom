// GLSL 1.50 4.3.8.1 "Input Layout Qualifiers": triangle_strip is no input layout qualifier: invalid.
#version 150
layout(triangle_strip) in;
layout(points, max_vertices = 1) out;
void main() { gl_Position = vec4(0.0); EmitVertex(); }
