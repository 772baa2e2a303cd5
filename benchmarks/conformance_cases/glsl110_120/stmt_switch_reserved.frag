// GLSL 1.10 §3.6 Keywords: switch and default are reserved for future use; using them results in an error.
// Expected: fail.
uniform int mode;
void main() {
    switch (mode) {
    default:
        gl_FragColor = vec4(1.0);
    }
}
