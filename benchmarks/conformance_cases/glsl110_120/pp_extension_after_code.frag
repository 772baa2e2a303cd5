// GLSL 1.10 §3.3 Preprocessor: unless an extension says otherwise, extension directives must occur before any non-preprocessor tokens.
// Expected: fail.
#version 110
uniform float k;
#extension GL_ARB_texture_rectangle : enable
void main() {
    gl_FragColor = vec4(k);
}
