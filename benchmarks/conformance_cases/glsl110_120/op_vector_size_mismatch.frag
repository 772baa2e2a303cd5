// GLSL 1.10 §5.9 Expressions: two vector operands of an arithmetic operator must be the same size.
// Expected: fail.
#version 110
void main() {
    vec3 a = vec3(1.0);
    vec2 b = vec2(1.0);
    gl_FragColor = vec4(a + b, 1.0);
}
