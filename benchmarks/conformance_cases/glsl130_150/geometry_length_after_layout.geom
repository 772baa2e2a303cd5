// GLSL 1.50 4.3.8.1 "Input Layout Qualifiers": length() of an unsized input sized by the layout: valid.
#version 150
layout(lines_adjacency) in;
in vec4 color[];
in float weight[4];
layout(line_strip, max_vertices = 4) out;
void main() { for (int i = 0; i < color.length(); i++) { gl_Position = color[i] * weight[i]; EmitVertex(); } }
