// GLSL 1.10 §7.1 Vertex Shader Special Variables: gl_Position is available only in the vertex language.
// Expected: fail.
#version 110
void main() {
    gl_Position = vec4(0.0);
    gl_FragColor = vec4(1.0);
}
