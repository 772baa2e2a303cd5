// GLSL 1.10 §5.9 Expressions: <, >, <= and >= operate only on scalar integer and floating-point expressions (use lessThan for vectors).
// Expected: fail.
#version 110
uniform vec2 a;
uniform vec2 b;
void main() {
    gl_FragColor = vec4(a < b ? 1.0 : 0.0);
}
