// GLSL 1.10 §4.3.4 Attribute: it is an error to declare an attribute variable in any shader other than a vertex shader.
// Expected: fail.
#version 110
attribute vec4 color;
void main() {
    gl_FragColor = color;
}
