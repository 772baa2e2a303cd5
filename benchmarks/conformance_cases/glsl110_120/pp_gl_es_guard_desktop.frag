// GLSL 1.10 §3.3 Preprocessor: without #version the shader is desktop GLSL 1.10, GL_ES is not defined, so the guarded precision statement is skipped and desktop built-ins (gl_Color) exist.
// Expected: pass.
#ifdef GL_ES
precision mediump float;
#endif
void main() {
    gl_FragColor = gl_Color;
}
