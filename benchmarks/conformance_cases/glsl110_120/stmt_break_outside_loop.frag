// GLSL 1.10 §6.4 Jumps: break may be used only within a loop.
// Expected: fail.
#version 110
void main() {
    gl_FragColor = vec4(1.0);
    break;
}
