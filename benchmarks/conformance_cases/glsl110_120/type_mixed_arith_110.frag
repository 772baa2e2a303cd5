// GLSL 1.10 §5.9 Expressions: the operands of a binary arithmetic operator must be of the same basic type (no int with vec3).
// Expected: fail.
#version 110
void main() {
    vec3 v = vec3(0.25) * 2;
    gl_FragColor = vec4(v, 1.0);
}
