// GLSL 1.10 §5.4.2 Vector and Matrix Constructors: it is an error to construct matrices from other matrices (no #version: version 110, 3.3).
// Expected: fail.
void main() {
    mat3 n = mat3(gl_ModelViewMatrix);
    gl_Position = vec4(n * gl_Normal, 1.0);
}
