// GLSL 1.10 §5.10 Vector and Matrix Operations: matrix * vector, vector * matrix and matrix * matrix are linear-algebraic.
// Expected: pass.
#version 110
uniform mat4 m;
attribute vec4 p;
void main() {
    vec4 a = m * p;
    vec4 b = p * m;
    mat4 c = m * m;
    gl_Position = a + b + c[0] * 2.0;
}
