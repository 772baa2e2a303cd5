// GLSL 1.10 §7.2 Fragment Shader Special Variables: gl_FrontFacing is a read-only built-in variable.
// Expected: fail.
#version 110
void main() {
    gl_FrontFacing = true;
    gl_FragColor = vec4(1.0);
}
