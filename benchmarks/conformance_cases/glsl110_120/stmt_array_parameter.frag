// GLSL 1.10 §6.1 Function Definitions: arrays are allowed as arguments when sized.
// Expected: pass.
#version 110
float sum(float a[2]) {
    return a[0] + a[1];
}
uniform float w[2];
void main() {
    gl_FragColor = vec4(sum(w));
}
