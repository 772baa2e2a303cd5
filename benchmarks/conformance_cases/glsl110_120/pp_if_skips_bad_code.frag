// GLSL 1.10 §3.3 Preprocessor: #if 0 groups are skipped as in C++; ill-formed GLSL inside them is never compiled.
// Expected: pass.
#if 0
void main() { this is not ( glsl
#endif
void main() {
    gl_FragColor = vec4(1.0);
}
