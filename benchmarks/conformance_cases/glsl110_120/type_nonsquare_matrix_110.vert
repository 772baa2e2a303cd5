// GLSL 1.10 §4.1.6 Matrices: only mat2, mat3 and mat4 exist; mat2x3 is no type in 1.10.
// Expected: fail.
#version 110
void main() {
    mat2x3 m = mat2x3(1.0);
    gl_Position = vec4(m[0], 1.0);
}
