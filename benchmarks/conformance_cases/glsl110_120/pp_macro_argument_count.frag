// GLSL 1.10 §3.3 Preprocessor: as in C++, a function-like macro is invoked with as many arguments as it has parameters.
// Expected: fail.
#version 110
#define ADD(a, b) ((a) + (b))
void main() {
    gl_FragColor = vec4(ADD(1.0));
}
