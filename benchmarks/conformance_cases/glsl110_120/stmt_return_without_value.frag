// GLSL 1.10 §6.4 Jumps: a function with a non-void return type must return a value of that type.
// Expected: fail.
#version 110
float f() {
    return;
}
void main() {
    gl_FragColor = vec4(f());
}
