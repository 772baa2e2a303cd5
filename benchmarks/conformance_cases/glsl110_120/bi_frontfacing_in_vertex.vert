// GLSL 1.10 §7.2 Fragment Shader Special Variables: gl_FrontFacing is a fragment shader built-in.
// Expected: fail.
#version 110
void main() {
    gl_Position = gl_FrontFacing ? vec4(1.0) : vec4(0.0);
}
