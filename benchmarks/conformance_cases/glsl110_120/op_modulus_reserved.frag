// GLSL 1.10 §5.9 Expressions: the operator modulus (%) is reserved for future use.
// Expected: fail.
#version 110
uniform int n;
void main() {
    int r = n % 2;
    gl_FragColor = vec4(float(r));
}
