// GLSL 1.50 4.3.8.1 "Input Layout Qualifiers": a layout must be declared before length() of an unsized input: invalid.
#version 150
in vec4 color[];
layout(points, max_vertices = 1) out;
void main() { gl_Position = vec4(float(color.length())); EmitVertex(); }
