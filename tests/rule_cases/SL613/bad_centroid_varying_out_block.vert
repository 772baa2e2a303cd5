#version 150
in vec4 position;
out Vertex {
    centroid varying vec2 uv; // expect: SL613, GL020
} vout;
void main() {
    vout.uv = position.xy;
    gl_Position = position;
}
