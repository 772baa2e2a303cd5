// GLSL 1.20 §8.3 Common Functions: isnan and isinf are GLSL 1.30, no built-ins of 1.20.
// Expected: fail.
#version 120
varying float x;
void main() {
    gl_FragColor = vec4(isnan(x) ? 1.0 : 0.0);
}
