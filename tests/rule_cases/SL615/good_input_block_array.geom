#version 150
layout(triangles) in;
layout(points, max_vertices = 3) out;
in Vertex {
    vec4 p;
} vin[];
void main() {
    for (int i = 0; i < 3; i++) {
        gl_Position = vin[i].p;
        EmitVertex();
    }
}
