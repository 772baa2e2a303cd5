// GLSL 1.10 §3.3 Preprocessor: an implementation that does not recognize the tokens after #pragma ignores the pragma.
// Expected: pass.
#version 110
#pragma shaderlab_unknown(on)
#pragma optimize(off)
#pragma debug(on)
void main() {
    gl_FragColor = vec4(1.0);
}
