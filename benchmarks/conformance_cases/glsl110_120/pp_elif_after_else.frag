// GLSL 1.10 §3.3 Preprocessor: as in C++, #elif cannot follow the #else of its group.
// Expected: fail.
#version 110
#if 0
#else
#elif 1
#endif
void main() {
    gl_FragColor = vec4(1.0);
}
