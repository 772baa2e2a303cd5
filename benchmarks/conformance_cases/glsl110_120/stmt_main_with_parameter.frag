// GLSL 1.10 §6.1 Function Definitions: main takes no arguments, returns no value and must be declared void.
// Expected: fail.
#version 110
void main(float x) {
    gl_FragColor = vec4(x);
}
