// GLSL 1.10 §3.3 Preprocessor: __VERSION__ substitutes 110 for this version of the language.
// Expected: pass.
#version 110
#if __VERSION__ == 110
void main() {
    gl_Position = vec4(0.0);
}
#else
not glsl at all
#endif
