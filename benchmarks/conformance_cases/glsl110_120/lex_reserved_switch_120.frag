// GLSL 1.20 §3.6 Keywords: switch is reserved for future use; using it results in an error.
// Expected: fail.
#version 120
uniform int mode;
void main() {
    float c = 0.0;
    switch (mode) {
    default:
        c = 1.0;
    }
    gl_FragColor = vec4(c);
}
