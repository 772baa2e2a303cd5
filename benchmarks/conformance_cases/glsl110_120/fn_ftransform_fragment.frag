// GLSL 1.10 §8.4 Geometric Functions: ftransform is for vertex shaders only.
// Expected: fail.
#version 110
void main() {
    gl_FragColor = ftransform();
}
