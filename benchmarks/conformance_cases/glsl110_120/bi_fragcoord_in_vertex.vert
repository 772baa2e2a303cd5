// GLSL 1.10 §7.2 Fragment Shader Special Variables: gl_FragCoord is available from within fragment shaders only.
// Expected: fail.
#version 110
void main() {
    gl_Position = gl_FragCoord;
}
