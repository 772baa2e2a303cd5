// GLSL 1.10 §5.9 Expressions: the arithmetic operators operate on integer and floating-point scalars, vectors and matrices, not Booleans.
// Expected: fail.
#version 110
void main() {
    bool b = true + false;
    gl_FragColor = vec4(float(b));
}
