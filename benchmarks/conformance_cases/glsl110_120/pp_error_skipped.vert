// GLSL 1.10 §3.3 Preprocessor: #if and #else operate as in C++, so an #error in a group not taken is not processed.
// Expected: pass.
#version 110
#if 0
#error never reached
#endif
void main() {
    gl_Position = vec4(0.0);
}
