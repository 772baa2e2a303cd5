// GLSL 1.20 §6.1 Function Definitions: it is a semantic error if the implicit conversions can make a call match several signatures.
// Expected: fail.
#version 120
float f(float a, int b) {
    return a;
}
float f(int a, float b) {
    return b;
}
void main() {
    gl_FragColor = vec4(f(1, 1));
}
