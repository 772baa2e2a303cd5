// GLSL 1.10 §4.3 Type Qualifiers: a uniform cannot have an initializer in 1.10 (no #version: version 110, 3.3).
// Expected: fail.
uniform float gain = 1.0;
void main() {
    gl_FragColor = vec4(gain);
}
