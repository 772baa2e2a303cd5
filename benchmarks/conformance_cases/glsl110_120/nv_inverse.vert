// GLSL 1.10 §8.5 Matrix Functions: matrixCompMult is the only matrix function; inverse is undeclared (no #version: version 110, 3.3).
// Expected: fail.
void main() {
    gl_Position = inverse(gl_ModelViewProjectionMatrix) * gl_Vertex;
}
