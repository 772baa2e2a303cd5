// GLSL 1.10 §7.2 Fragment Shader Special Variables: gl_FragCoord is a read-only variable.
// Expected: fail.
#version 110
void main() {
    gl_FragCoord = vec4(0.0);
    gl_FragColor = vec4(1.0);
}
