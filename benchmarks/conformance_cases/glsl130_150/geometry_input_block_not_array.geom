// GLSL 1.50 4.3.7 "Interface Blocks": geometry shader input blocks must be declared as arrays: invalid.
#version 150
layout(triangles) in;
layout(points, max_vertices = 1) out;
in Vertex { vec4 color; } vin;
void main() { gl_Position = vin.color; EmitVertex(); }
