// GLSL 1.10 §3.3 Preprocessor: #define is as standard for C++, where redefining a macro with another replacement list is ill-formed.
// Expected: fail.
#version 110
#define SCALE 1.0
#define SCALE 2.0
void main() {
    gl_FragColor = vec4(SCALE);
}
