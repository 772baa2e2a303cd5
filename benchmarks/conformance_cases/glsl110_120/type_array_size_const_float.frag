// GLSL 1.10 §4.1.9 Arrays: the size must be an integral constant expression; 2.0 is a float.
// Expected: fail.
#version 110
uniform vec4 colors[2.0];
void main() {
    gl_FragColor = colors[0];
}
