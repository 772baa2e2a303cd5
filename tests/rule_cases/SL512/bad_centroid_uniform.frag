#version 120
centroid uniform vec4 color; // expect: SL512
void main() {
    gl_FragColor = color;
}
