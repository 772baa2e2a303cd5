// GLSL 1.10 §3.3 Preprocessor: as in C++, a macro may be redefined with an identical replacement list; #undef of an unknown name is allowed.
// Expected: pass.
#version 110
#define SCALE 1.0
#define SCALE 1.0
#undef NEVER_DEFINED
void main() {
    gl_FragColor = vec4(SCALE);
}
