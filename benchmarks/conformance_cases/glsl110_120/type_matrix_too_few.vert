// GLSL 1.10 §5.4.2 Vector and Matrix Constructors: there must be enough components to initialize the matrix; mat2 needs 4.
// Expected: fail.
#version 110
void main() {
    mat2 a = mat2(1.0, 2.0, 3.0);
    gl_Position = vec4(a[0], 0.0, 1.0);
}
