// GLSL 1.50 4.3.7 "Interface Blocks": an input block array and an output block with instance names: valid.
#version 150
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;
in Vertex { vec4 color; vec2 uv; } vin[];
out Fragment { vec4 color; } vout;
void main() {
    for (int i = 0; i < 3; i++) { vout.color = vin[i].color; gl_Position = gl_in[i].gl_Position; EmitVertex(); }
    EndPrimitive();
}
