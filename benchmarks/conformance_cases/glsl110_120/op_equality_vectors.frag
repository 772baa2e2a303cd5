// GLSL 1.10 §5.9 Expressions: == and != on vectors give one scalar Boolean.
// Expected: pass.
#version 110
uniform vec2 a;
uniform vec2 b;
void main() {
    bool same = a == b;
    gl_FragColor = vec4(same != (a != b) ? 1.0 : 0.0);
}
