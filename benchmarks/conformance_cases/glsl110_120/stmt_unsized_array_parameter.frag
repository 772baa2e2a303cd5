// GLSL 1.10 §4.1.9 Arrays: arrays declared as formal parameters in a function declaration must specify a size.
// Expected: fail.
#version 110
float first(float a[]) {
    return a[0];
}
uniform float w[2];
void main() {
    gl_FragColor = vec4(first(w));
}
