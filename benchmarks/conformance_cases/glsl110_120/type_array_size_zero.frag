// GLSL 1.10 §4.1.9 Arrays: a declared size must be greater than zero.
// Expected: fail.
#version 110
uniform float weights[0];
void main() {
    gl_FragColor = vec4(1.0);
}
