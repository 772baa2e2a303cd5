// GLSL 1.10 §6.1.1 Function Calling Conventions: a const parameter is read-only (4.3), it cannot be written.
// Expected: fail.
#version 110
float bump(const float x) {
    x = x + 1.0;
    return x;
}
void main() {
    gl_FragColor = vec4(bump(1.0));
}
