// GLSL 1.10 §5.4.2 Vector and Matrix Constructors: it is an error to construct matrices from other matrices (reserved for future use).
// Expected: fail.
#version 110
uniform mat4 m;
void main() {
    mat3 n = mat3(m);
    gl_Position = vec4(n[0], 1.0);
}
