#version 150
in vec4 position;
out Vertex {
    centroid out vec2 uv;
    flat int id;
} vout;
void main() {
    vout.uv = position.xy;
    vout.id = 1;
    gl_Position = position;
}
