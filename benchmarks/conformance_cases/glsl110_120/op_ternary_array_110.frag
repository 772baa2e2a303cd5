// GLSL 1.10 §5.9 Expressions: the second and third expressions of ?: must be the same type, but can be of any type other than an array.
// Expected: fail.
#version 110
uniform bool flag;
uniform float a[2];
uniform float b[2];
void main() {
    gl_FragColor = vec4((flag ? a : b)[1]);
}
