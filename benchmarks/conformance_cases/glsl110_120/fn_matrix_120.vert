// GLSL 1.20 §8.5 Matrix Functions: outerProduct and transpose.
// Expected: pass.
#version 120
attribute vec3 a;
attribute vec2 b;
void main() {
    mat2x3 m = outerProduct(a, b);
    mat3x2 t = transpose(m);
    gl_Position = vec4(m[0] + vec3(t[0], 0.0), 1.0);
}
