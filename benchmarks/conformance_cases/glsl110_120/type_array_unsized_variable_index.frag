// GLSL 1.10 §4.1.9 Arrays: an array indexed with a non-constant expression must have its size declared before that use.
// Expected: fail.
#version 110
uniform vec4 colors[];
uniform int which;
void main() {
    gl_FragColor = colors[which];
}
