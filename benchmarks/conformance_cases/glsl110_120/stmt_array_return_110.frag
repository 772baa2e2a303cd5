// GLSL 1.10 §6.1 Function Definitions: arrays are allowed as arguments, but not as the return type of a function.
// Expected: fail.
#version 110
float[2] pair() {
    float a[2];
    a[0] = 1.0;
    a[1] = 2.0;
    return a;
}
void main() {
    gl_FragColor = vec4(1.0);
}
