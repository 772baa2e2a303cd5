// GLSL 1.10 §5.10 Vector and Matrix Operations: mat4 * vec3 has no defined size match.
// Expected: fail.
#version 110
uniform mat4 m;
attribute vec3 p;
void main() {
    gl_Position = vec4(m * p, 1.0);
}
