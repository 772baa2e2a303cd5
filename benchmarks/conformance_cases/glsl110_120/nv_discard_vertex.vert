// GLSL 1.10 §6.4 Jumps: discard is only allowed within fragment shaders (no #version: version 110, 3.3).
// Expected: fail.
void main() {
    gl_Position = gl_Vertex;
    if (gl_Vertex.x > 1.0)
        discard;
}
