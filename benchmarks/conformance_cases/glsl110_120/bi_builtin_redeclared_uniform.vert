// GLSL 1.10 §3.7 Identifiers: names starting with gl_ may not be declared in a shader; the built-in uniform gl_ModelViewMatrix cannot be redeclared.
// Expected: fail.
#version 110
uniform mat4 gl_ModelViewMatrix;
void main() {
    gl_Position = gl_ModelViewMatrix * gl_Vertex;
}
