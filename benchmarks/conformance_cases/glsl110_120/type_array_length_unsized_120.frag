// GLSL 1.20 §4.1.9 Arrays: the length method cannot be called on an array that has not been explicitly sized.
// Expected: fail.
#version 120
uniform float w[];
void main() {
    gl_FragColor = vec4(w[1], float(w.length()), 0.0, 1.0);
}
