// GLSL 1.10 §6.1 Function Definitions: a call must match a declaration's parameters (overloads are resolved by number and type of arguments).
// Expected: fail.
#version 110
float f(float a, float b) {
    return a + b;
}
void main() {
    gl_FragColor = vec4(f(1.0));
}
