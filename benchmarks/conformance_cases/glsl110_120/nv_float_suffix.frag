// GLSL 1.10 §4.1.4 Floats: no suffix on floating-point constants in 1.10 (no #version: version 110, 3.3).
// Expected: fail.
void main() {
    gl_FragColor = vec4(1.0f);
}
