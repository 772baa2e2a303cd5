// GLSL 1.10 §4.3.4 Attribute: attribute variables cannot be declared as arrays.
// Expected: fail.
#version 110
attribute vec4 weights[2];
void main() {
    gl_Position = weights[0];
}
