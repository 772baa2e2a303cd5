// GLSL 1.20 §5.9 Expressions: with one floating-point operand the other integer operand is converted (4.1.10).
// Expected: pass.
#version 120
void main() {
    vec3 v = vec3(0.25) * 2;
    float f = 1 + 0.5;
    gl_FragColor = vec4(v, f);
}
