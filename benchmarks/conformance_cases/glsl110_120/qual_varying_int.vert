// GLSL 1.10 §4.3.6 Varying: varying can be used only with float, vec2-4, mat2-4 and arrays of these.
// Expected: fail.
#version 110
varying int level;
void main() {
    level = 1;
    gl_Position = vec4(0.0);
}
