// GLSL 1.20 §4.3.3 Constant Expressions: a call to a user-defined function is no constant expression.
// Expected: fail.
#version 120
float twice(float x) {
    return 2.0 * x;
}
const float k = twice(1.0);
void main() {
    gl_Position = vec4(k);
}
