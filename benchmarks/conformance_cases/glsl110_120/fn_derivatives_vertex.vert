// GLSL 1.10 §8.8 Fragment Processing Functions: fragment processing functions are only available in fragment shaders.
// Expected: fail.
#version 110
attribute vec4 p;
void main() {
    gl_Position = vec4(dFdx(p.x));
}
