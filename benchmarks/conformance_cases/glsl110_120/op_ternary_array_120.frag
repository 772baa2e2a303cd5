// GLSL 1.20 §5.9 Expressions: the second and third expressions of ?: can be any type, as long as their types match (arrays too).
// Expected: pass.
#version 120
uniform bool flag;
uniform float a[2];
uniform float b[2];
void main() {
    float c[2] = flag ? a : b;
    gl_FragColor = vec4(c[0]);
}
