// GLSL 1.20 §5.9 Expressions: the operator modulus (%) is reserved for future use.
// Expected: fail.
#version 120
uniform int n;
void main() {
    int r = n % 2;
    gl_Position = vec4(float(r));
}
