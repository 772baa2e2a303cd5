// GLSL 1.20 §5.9 Expressions: the second and third expressions of ?: match after an implicit conversion (int to float).
// Expected: pass.
#version 120
uniform bool flag;
void main() {
    float f = flag ? 1 : 2.0;
    gl_FragColor = vec4(f);
}
