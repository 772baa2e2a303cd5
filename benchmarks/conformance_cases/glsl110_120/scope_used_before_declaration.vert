// GLSL 1.10 §4.2 Scoping: a global's scope starts where it is declared; a use before that refers to no variable.
// Expected: fail.
#version 110
void main() {
    gl_Position = offset;
}
uniform vec4 offset;
