// GLSL 1.10 §5.9 Expressions: the operand of ++ must be an l-value.
// Expected: fail.
#version 110
void main() {
    float a = 1.0;
    float b = 2.0;
    (a + b)++;
    gl_FragColor = vec4(a);
}
