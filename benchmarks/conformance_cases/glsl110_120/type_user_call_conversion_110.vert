// GLSL 1.10 §6.1 Function Definitions: an exact match of the signature is sought; no promotion of argument types is done.
// Expected: fail.
#version 110
float halve(float x) {
    return x * 0.5;
}
void main() {
    gl_Position = vec4(halve(3));
}
