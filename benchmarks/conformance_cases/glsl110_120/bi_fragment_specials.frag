// GLSL 1.10 §7.2 Fragment Shader Special Variables: gl_FragCoord and gl_FrontFacing are read, gl_FragDepth written.
// Expected: pass.
#version 110
void main() {
    gl_FragDepth = gl_FragCoord.z;
    gl_FragColor = gl_FrontFacing ? vec4(1.0) : gl_FragCoord;
}
