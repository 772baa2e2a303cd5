// GLSL 1.10 §7.6 Varying Variables: gl_PointCoord is no built-in of GLSL 1.10 (it was added in 1.20); the name is undeclared.
// Expected: fail.
#version 110
void main() {
    gl_FragColor = vec4(gl_PointCoord, 0.0, 1.0);
}
