// GLSL 1.10 §4.3.4 Attribute: attribute variables are read-only in the vertex shader.
// Expected: fail.
#version 110
attribute vec4 position;
void main() {
    position = vec4(0.0);
    gl_Position = position;
}
