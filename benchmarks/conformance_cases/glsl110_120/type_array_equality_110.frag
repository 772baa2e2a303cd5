// GLSL 1.10 §5.9 Expressions: the equality operators operate on all types except arrays.
// Expected: fail.
#version 110
uniform float a[2];
uniform float b[2];
void main() {
    gl_FragColor = vec4(a == b ? 1.0 : 0.0);
}
