// GLSL 1.10 §6.1 Function Definitions: no promotion of argument types; halve(3) matches no halve(float) (no #version: version 110, 3.3).
// Expected: fail.
float halve(float x) {
    return x * 0.5;
}
void main() {
    gl_Position = gl_Vertex * halve(3);
}
