// GLSL 1.20 §6.1 Function Definitions: a call to a user function converts an int argument to its float parameter.
// Expected: pass.
#version 120
float halve(float x) {
    return x * 0.5;
}
void main() {
    gl_Position = vec4(halve(3));
}
