// GLSL 1.10 §3.3 Preprocessor: the #version directive must occur before anything else, except for comments and white space.
// Expected: fail.
float early;
#version 110
void main() {
    gl_FragColor = vec4(1.0);
}
