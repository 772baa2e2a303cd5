// GLSL 1.10 §6.1 Function Definitions: the returned expression must have the declared return type (no implicit conversion).
// Expected: fail.
#version 110
vec3 f() {
    return vec4(1.0);
}
void main() {
    gl_FragColor = vec4(f(), 1.0);
}
