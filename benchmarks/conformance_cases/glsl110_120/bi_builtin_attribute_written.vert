// GLSL 1.10 §7.3 Vertex Shader Built-In Attributes: built-in attributes are attributes, read-only in the vertex shader (4.3.4).
// Expected: fail.
#version 110
void main() {
    gl_Normal = vec3(0.0);
    gl_Position = gl_Vertex;
}
