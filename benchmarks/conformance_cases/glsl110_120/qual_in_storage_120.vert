// GLSL 1.20 §4.3 Storage Qualifiers: globals can only use const, attribute, uniform or varying; in is a parameter qualifier (in variables are GLSL 1.30).
// Expected: fail.
#version 120
in vec4 position;
void main() {
    gl_Position = position;
}
