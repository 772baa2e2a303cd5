// GLSL 1.10 §4.1.9 Arrays: no array initializers or constructors in 1.10 (no #version: version 110, 3.3).
// Expected: fail.
void main() {
    float w[2] = float[2](0.5, 0.5);
    gl_Position = gl_Vertex * w[0];
}
