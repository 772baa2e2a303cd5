// GLSL 1.20 §4.6.1 The Invariant Qualifier: invariant on a varying declaration and on a previously declared built-in output.
// Expected: pass.
#version 120
invariant gl_Position;
invariant varying vec4 color;
void main() {
    color = vec4(1.0);
    gl_Position = vec4(0.0);
}
