// GLSL 1.10 §6.4 Jumps: continue is used only in loops.
// Expected: fail.
#version 110
void main() {
    gl_Position = vec4(0.0);
    if (gl_Position.x > 0.0)
        continue;
}
