// GLSL 1.10 §4.1.4 Floats: floating-point constants have no suffix in 1.10 (f and F were added in GLSL 1.20).
// Expected: fail.
#version 110
void main() {
    gl_FragColor = vec4(0.5f);
}
