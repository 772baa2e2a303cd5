#version 150
layout(points) in;
layout(points, max_vertices = 1) out;
out Vertex { vec4 color; } vout[]; // expect: SL612
void main() {
    vout[0].color = vec4(1.0);
    gl_Position = gl_in[0].gl_Position;
    EmitVertex();
}
