// GLSL 1.10 §6.1.1 Function Calling Conventions: no qualifier is allowed on the return type of a function.
// Expected: fail.
#version 110
const float halve(float x) {
    return x * 0.5;
}
void main() {
    gl_FragColor = vec4(halve(1.0));
}
