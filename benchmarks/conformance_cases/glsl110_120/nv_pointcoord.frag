// GLSL 1.10 §7.2 Fragment Shader Special Variables: gl_PointCoord is not a 1.10 built-in (no #version: version 110, 3.3).
// Expected: fail.
void main() {
    gl_FragColor = vec4(gl_PointCoord, 0.0, 1.0);
}
