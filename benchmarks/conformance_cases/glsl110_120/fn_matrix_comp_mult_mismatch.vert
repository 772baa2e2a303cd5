// GLSL 1.10 §8.5 Matrix Functions: matrixCompMult takes two matrices of the same type.
// Expected: fail.
#version 110
void main() {
    mat2 m = matrixCompMult(mat2(1.0), mat3(1.0));
    gl_Position = vec4(m[0], 0.0, 1.0);
}
