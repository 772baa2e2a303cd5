#version 150
layout(points, max_vertices = 1) out;
in vec4 color[2];
in Vertex { vec2 uv; } vin[3]; // expect: SL611
void main() {
    gl_Position = color[0] + vec4(vin[0].uv, 0.0, 1.0);
    EmitVertex();
}
