// GLSL 1.10 §4.3 Type Qualifiers: local variables can only use the qualifier const.
// Expected: fail.
#version 110
void main() {
    varying vec4 v;
    v = vec4(1.0);
    gl_Position = v;
}
