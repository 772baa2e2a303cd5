// GLSL 1.20 §4.1.9 Arrays: implicitly sized arrays cannot be assigned to; both operands of = must be explicitly sized (5.7).
// Expected: fail.
#version 120
uniform float a[2];
void main() {
    float b[];
    b = a;
    gl_FragColor = vec4(b[0]);
}
