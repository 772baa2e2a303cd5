// GLSL 1.10 §3.3 Preprocessor: defined identifier and defined ( identifier ) may be used in #if expressions.
// Expected: pass.
#version 110
#define A 1
#if defined(A) && !defined B
uniform vec4 color;
#else
syntax error here
#endif
void main() {
    gl_FragColor = color;
}
