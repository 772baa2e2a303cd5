// GLSL 1.10 §3.3 Preprocessor: the #version directive must occur before anything else; a second one follows the first.
// Expected: fail.
#version 110
#version 110
void main() {
    gl_FragColor = vec4(1.0);
}
