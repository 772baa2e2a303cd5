// GLSL 1.50 4.3.8.1 "Input Layout Qualifiers": only one argument is accepted: invalid.
#version 150
layout(points, lines) in;
layout(points, max_vertices = 1) out;
void main() { gl_Position = vec4(0.0); EmitVertex(); }
