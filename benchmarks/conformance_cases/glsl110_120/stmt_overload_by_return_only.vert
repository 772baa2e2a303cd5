// GLSL 1.10 §6.1 Function Definitions: overloading is by parameter types; two functions differing only in return type are an error.
// Expected: fail.
#version 110
float f(float x) {
    return x;
}
int f(float x) {
    return 1;
}
void main() {
    gl_Position = vec4(f(1.0));
}
