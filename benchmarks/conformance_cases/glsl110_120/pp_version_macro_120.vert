// GLSL 1.20 §3.3 Preprocessor: __VERSION__ substitutes 120 for this version of the language.
// Expected: pass.
#version 120
#if __VERSION__ != 120
not glsl at all
#endif
void main() {
    gl_Position = vec4(0.0);
}
