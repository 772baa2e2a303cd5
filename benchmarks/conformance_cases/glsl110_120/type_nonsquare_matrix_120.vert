// GLSL 1.20 §4.1.6 Matrices: mat2x3 has 2 columns of vec3; mat3x2 * vec3 gives a vec2.
// Expected: pass.
#version 120
void main() {
    mat2x3 m = mat2x3(1.0);
    mat3x2 n = mat3x2(1.0);
    vec2 v = n * m[0];
    gl_Position = vec4(m[1], v.x);
}
