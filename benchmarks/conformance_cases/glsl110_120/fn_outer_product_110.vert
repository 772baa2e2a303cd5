// GLSL 1.10 §8.5 Matrix Functions: matrixCompMult is the only matrix function of 1.10; outerProduct is GLSL 1.20.
// Expected: fail.
#version 110
attribute vec3 a;
void main() {
    mat3 m = outerProduct(a, a);
    gl_Position = vec4(m[0], 1.0);
}
