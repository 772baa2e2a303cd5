// GLSL 1.10 §3.6 Keywords: invariant is no keyword of GLSL 1.10 (it is GLSL 1.20's 4.6.1), so this declaration is a syntax error.
// Expected: fail.
#version 110
invariant varying vec4 color;
void main() {
    color = vec4(1.0);
    gl_Position = vec4(0.0);
}
