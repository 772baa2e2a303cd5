// GLSL 1.10 §5.8 Assignments: non-dereferenced arrays cannot be l-values.
// Expected: fail.
#version 110
uniform float a[2];
void main() {
    float b[2];
    b = a;
    gl_FragColor = vec4(b[0]);
}
