// GLSL 1.20 §5.4.2 Vector and Matrix Constructors: if a matrix argument is given to a matrix constructor, it is an error to have any other arguments.
// Expected: fail.
#version 120
uniform mat2 m;
void main() {
    mat3 n = mat3(m, 1.0);
    gl_Position = vec4(n[0], 1.0);
}
