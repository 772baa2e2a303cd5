// GLSL 1.10 §6.1 Function Definitions: a function declared void cannot return a value (return with an expression needs a non-void function, 6.4).
// Expected: fail.
#version 110
void f() {
    return 1.0;
}
void main() {
    f();
    gl_FragColor = vec4(1.0);
}
