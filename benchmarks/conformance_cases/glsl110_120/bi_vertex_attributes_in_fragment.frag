// GLSL 1.10 §7.3 Vertex Shader Built-In Attributes: gl_Vertex is available only to vertex shaders.
// Expected: fail.
#version 110
void main() {
    gl_FragColor = gl_Vertex;
}
