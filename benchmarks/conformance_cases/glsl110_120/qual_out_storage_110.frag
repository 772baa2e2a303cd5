// GLSL 1.10 §4.3 Type Qualifiers: globals can only use const, attribute, uniform or varying; out is a parameter qualifier (out variables are GLSL 1.30).
// Expected: fail.
#version 110
out vec4 color;
void main() {
    color = vec4(1.0);
}
