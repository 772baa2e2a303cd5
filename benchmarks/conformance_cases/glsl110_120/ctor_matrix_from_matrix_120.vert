// GLSL 1.20 §5.4.2 Vector and Matrix Constructors: a matrix may be constructed from a matrix.
// Expected: pass.
#version 120
uniform mat4 m;
void main() {
    mat3 n = mat3(m);
    mat4 k = mat4(n);
    gl_Position = k[0] + vec4(n[1], 1.0);
}
