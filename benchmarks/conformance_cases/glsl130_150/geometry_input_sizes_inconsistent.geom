// GLSL 1.50 4.3.8.1 "Input Layout Qualifiers": input arrays of sizes 2 and 3 are inconsistent: invalid.
#version 150
in vec4 a[2];
in vec4 b[3];
layout(points, max_vertices = 1) out;
void main() { gl_Position = a[0] + b[0]; EmitVertex(); }
