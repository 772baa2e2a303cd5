// GLSL 1.20 §8.5 Matrix Functions: determinant is GLSL 1.50 and is no built-in of 1.20.
// Expected: fail.
#version 120
uniform mat3 m;
void main() {
    gl_Position = vec4(determinant(m));
}
