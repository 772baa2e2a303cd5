// GLSL 1.20 §8.5 Matrix Functions: matrixCompMult, outerProduct and transpose; inverse is GLSL 1.40 and is no built-in of 1.20.
// Expected: fail.
#version 120
uniform mat4 m;
void main() {
    gl_Position = inverse(m) * gl_Vertex;
}
