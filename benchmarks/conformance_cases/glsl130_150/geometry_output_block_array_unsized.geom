// GLSL 1.50 4.3.7 "Interface Blocks": all other input and output block arrays must specify an array size: invalid.
#version 150
layout(points) in;
layout(points, max_vertices = 1) out;
out Vertex { vec4 color; } vout[];
void main() { vout[0].color = vec4(1.0); gl_Position = vec4(0.0); EmitVertex(); }
