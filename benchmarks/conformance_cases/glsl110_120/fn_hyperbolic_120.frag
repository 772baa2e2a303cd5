// GLSL 1.20 §8.1 Angle and Trigonometry Functions: sinh, cosh and tanh are GLSL 1.30, no built-ins of 1.20.
// Expected: fail.
#version 120
varying float x;
void main() {
    gl_FragColor = vec4(sinh(x));
}
