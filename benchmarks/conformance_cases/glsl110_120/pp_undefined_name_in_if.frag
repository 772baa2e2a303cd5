// GLSL 1.10 §3.3 Preprocessor: #if operates as is standard for C++ preprocessors, where a name that is no macro evaluates to 0.
// Expected: pass.
#version 110
#if SHADERLAB_NOT_DEFINED
not glsl
#endif
void main() {
    gl_FragColor = vec4(1.0);
}
