#version 150
layout(triangles) in;
layout(points, max_vertices = 1) out;
in Vertex { vec4 color; } vin[];
uniform Lights { vec4 position; } lights[2];
out vec4 fcolor;
void main() {
    fcolor = vin[2].color + lights[1].position;
    gl_Position = gl_in[0].gl_Position;
    EmitVertex();
}
