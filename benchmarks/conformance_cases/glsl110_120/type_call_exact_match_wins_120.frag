// GLSL 1.20 §6.1 Function Definitions: an exact match is used and the other signatures are ignored.
// Expected: pass.
#version 120
float f(float a, int b) {
    return a;
}
float f(int a, float b) {
    return b;
}
void main() {
    gl_FragColor = vec4(f(1.0, 1) + f(1, 1.0));
}
