// GLSL 1.10 §5.9 Expressions: the operands of the relational operators must have matching types; int and float do not.
// Expected: fail.
#version 110
uniform float level;
void main() {
    gl_FragColor = vec4(level > 1 ? 1.0 : 0.0);
}
