// GLSL 1.10 §4.3 Type Qualifiers: function parameters can only use the in, out, inout or const qualifiers.
// Expected: fail.
#version 110
float scale(uniform float x) {
    return x;
}
void main() {
    gl_FragColor = vec4(scale(1.0));
}
