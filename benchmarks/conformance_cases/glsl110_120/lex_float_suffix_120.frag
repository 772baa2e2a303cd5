// GLSL 1.20 §4.1.4 Floats: floating-suffix f or F is allowed.
// Expected: pass.
#version 120
void main() {
    gl_FragColor = vec4(0.5f, 1.0F, 2e-1f, 1.f);
}
