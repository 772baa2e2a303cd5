// GLSL 1.20 §8.5 Matrix Functions: outerProduct(vec2 c, vec3 r) is a mat3x2 (3 columns, 2 rows).
// Expected: pass.
#version 120
attribute vec2 c;
attribute vec3 r;
void main() {
    mat3x2 m = outerProduct(c, r);
    gl_Position = vec4(m[0], m[2]);
}
