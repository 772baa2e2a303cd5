// GLSL 1.10 §3.6 Keywords: invariant is not a 1.10 keyword, so invariant gl_Position; is a syntax error (no #version: version 110, 3.3).
// Expected: fail.
invariant gl_Position;
void main() {
    gl_Position = gl_Vertex;
}
