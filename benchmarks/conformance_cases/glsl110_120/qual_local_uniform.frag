// GLSL 1.10 §4.3 Type Qualifiers: local variables can only use the qualifier const.
// Expected: fail.
#version 110
void main() {
    uniform float u;
    gl_FragColor = vec4(u);
}
