// GLSL 1.10 §5.9 Expressions: unary minus operates on integer and floating-point values only.
// Expected: fail.
#version 110
void main() {
    bool b = -true;
    gl_FragColor = vec4(float(b));
}
