// GLSL 1.10 §3.3 Preprocessor: comments and white space may precede #version.
// Expected: pass.
/* a block comment */

// a line comment
#version 110
void main() {
    gl_FragColor = vec4(1.0);
}
