// GLSL 1.10 §3.3 Preprocessor: #if operates as standard for C++, where each #if needs its #endif.
// Expected: fail.
#version 110
#if 1
void main() {
    gl_FragColor = vec4(1.0);
}
