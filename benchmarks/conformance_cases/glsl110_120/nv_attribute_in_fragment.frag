// GLSL 1.10 §4.3.4 Attribute: it is an error to declare an attribute variable in a fragment shader (no #version: version 110, 3.3).
// Expected: fail.
attribute vec4 color;
void main() {
    gl_FragColor = color;
}
