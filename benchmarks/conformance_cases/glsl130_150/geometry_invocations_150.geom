// GLSL 1.50 4.3.8.1 "Input Layout Qualifiers": the geometry input layout identifiers are the five primitives (invocations is GLSL 4.00 or GL_ARB_gpu_shader5): invalid.
#version 150
layout(triangles, invocations = 2) in;
layout(triangle_strip, max_vertices = 3) out;
void main() { gl_Position = gl_in[0].gl_Position; EmitVertex(); }
