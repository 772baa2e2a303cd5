// GLSL 1.10 §7.1 Vertex Shader Special Variables: gl_ClipVertex is available only in the vertex language.
// Expected: fail.
#version 110
void main() {
    gl_FragColor = gl_ClipVertex;
}
