// GLSL 1.10 §4.3.5 Uniform: all uniform variables are read-only.
// Expected: fail.
#version 110
uniform vec4 offset;
void main() {
    offset = vec4(1.0);
    gl_Position = offset;
}
