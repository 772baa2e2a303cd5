// GLSL 1.10 §6.1.1 Function Calling Conventions: the const qualifier cannot be used with out or inout.
// Expected: fail.
#version 110
void set(const out float x) {
    x = 1.0;
}
void main() {
    float y;
    set(y);
    gl_FragColor = vec4(y);
}
