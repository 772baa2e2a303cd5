// GLSL 1.50 4.3.8.1 "Input Layout Qualifiers": triangles_adjacency inputs have size 6: valid.
#version 150
layout(triangles_adjacency) in;
in vec3 normal[6];
layout(triangle_strip, max_vertices = 3) out;
void main() { for (int i = 0; i < 6; i += 2) { gl_Position = vec4(normal[i], 1.0); EmitVertex(); } }
