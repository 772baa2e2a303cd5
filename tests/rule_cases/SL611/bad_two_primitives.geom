#version 150
layout(points, lines) in; // expect: SL611
layout(points, max_vertices = 1) out;
void main() {
    gl_Position = gl_in[0].gl_Position;
    EmitVertex();
}
