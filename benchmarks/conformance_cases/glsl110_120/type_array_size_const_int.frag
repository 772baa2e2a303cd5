// GLSL 1.10 §4.3.3 Integral Constant Expressions: a const int and an expression of integral constants are sizes.
// Expected: pass.
#version 110
const int N = 2;
uniform vec4 colors[N * 2 + 1];
void main() {
    gl_FragColor = colors[N + 2];
}
