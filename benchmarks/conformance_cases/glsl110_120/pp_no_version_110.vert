// GLSL 1.10 §3.3 Preprocessor: a shader without #version is treated as targeting version 110 (attribute, varying, ftransform).
// Expected: pass.
attribute vec4 position;
varying vec4 color;
void main() {
    color = gl_Color;
    gl_Position = ftransform() + position * 0.0;
}
