// GLSL 1.10 §7.2 Fragment Shader Special Variables: gl_FragDepth is a fragment shader output.
// Expected: fail.
#version 110
void main() {
    gl_FragDepth = 0.5;
    gl_Position = vec4(0.0);
}
