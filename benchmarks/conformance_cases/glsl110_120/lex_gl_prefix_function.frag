// GLSL 1.10 §3.7 Identifiers: identifiers starting with gl_ may not be declared as a function.
// Expected: fail.
#version 110
float gl_half(float x) {
    return x * 0.5;
}
void main() {
    gl_FragColor = vec4(gl_half(1.0));
}
