// GLSL 1.10 §3.3 Preprocessor: #define works as in C++, with and without macro parameters.
// Expected: pass.
#version 110
#define SQUARE(x) ((x) * (x))
void main() {
    gl_FragColor = vec4(SQUARE(0.5));
}
