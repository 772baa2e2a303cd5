// GLSL 1.10 §6.1 Function Definitions: user-defined functions can have multiple declarations, but only one definition.
// Expected: fail.
#version 110
float f(float x) {
    return x;
}
float f(float x) {
    return 2.0 * x;
}
void main() {
    gl_Position = vec4(f(1.0));
}
