// GLSL 1.10 §6.1 Function Definitions: no promotion of argument types; half(3) matches no half(float) (no #version: version 110, 3.3).
// Expected: fail.
float half(float x) {
    return x * 0.5;
}
void main() {
    gl_Position = gl_Vertex * half(3);
}
