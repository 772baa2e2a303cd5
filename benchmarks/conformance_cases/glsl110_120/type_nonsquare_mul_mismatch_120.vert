// GLSL 1.20 §5.10 Vector and Matrix Operations: mat2x3 * vec3 is undefined (the vector's size must equal the matrix's column count, 2).
// Expected: fail.
#version 120
void main() {
    mat2x3 m = mat2x3(1.0);
    vec3 v = m * vec3(1.0);
    gl_Position = vec4(v, 1.0);
}
