// GLSL 1.10 §4.1.9 Arrays: there is no mechanism for initializing arrays at declaration time (array constructors are GLSL 1.20).
// Expected: fail.
#version 110
void main() {
    float w[2] = float[2](0.25, 0.75);
    gl_Position = vec4(w[0]);
}
