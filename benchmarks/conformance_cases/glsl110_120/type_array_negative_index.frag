// GLSL 1.10 §4.1.9 Arrays: it is illegal to index an array with a negative constant expression.
// Expected: fail.
#version 110
uniform vec4 colors[3];
void main() {
    gl_FragColor = colors[-1];
}
