// GLSL 1.10 §4.1.9 Arrays: an unsized array indexed only with integral constant expressions needs no declared size.
// Expected: pass.
#version 110
uniform vec4 colors[];
void main() {
    gl_FragColor = colors[0] + colors[2];
}
