// GLSL 1.10 §6.4 Jumps: the discard keyword is only allowed within fragment shaders.
// Expected: fail.
#version 110
void main() {
    gl_Position = vec4(0.0);
    discard;
}
