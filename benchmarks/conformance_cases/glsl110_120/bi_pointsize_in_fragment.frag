// GLSL 1.10 §7.1 Vertex Shader Special Variables: gl_PointSize is available only in the vertex language.
// Expected: fail.
#version 110
void main() {
    gl_FragColor = vec4(gl_PointSize);
}
