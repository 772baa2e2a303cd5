// GLSL 1.10 §3.3 Preprocessor: as in C++, #else and #endif need an open #if.
// Expected: fail.
#version 110
#else
#endif
void main() {
    gl_FragColor = vec4(1.0);
}
