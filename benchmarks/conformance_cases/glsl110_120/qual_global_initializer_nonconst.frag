// GLSL 1.10 §4.3 Type Qualifiers: a global without a qualifier may be initialized; it is set before main runs.
// Expected: pass.
#version 110
float gain = 0.5;
void main() {
    gain *= 2.0;
    gl_FragColor = vec4(gain);
}
