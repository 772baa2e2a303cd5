// GLSL 1.10 §4.3.6 Varying: varying variables cannot be structures.
// Expected: fail.
#version 110
struct S {
    vec4 a;
};
varying S s;
void main() {
    s.a = vec4(1.0);
    gl_Position = vec4(0.0);
}
