// GLSL 1.10 §4.1.9 Arrays: indexing a sized array with an integral constant expression >= its size is illegal.
// Expected: fail.
#version 110
uniform vec4 colors[3];
void main() {
    gl_FragColor = colors[3];
}
