// GLSL 1.10 §5.8 Assignments: the ternary operator is not allowed as an l-value.
// Expected: fail.
#version 110
uniform bool flag;
void main() {
    float a = 0.0;
    float b = 0.0;
    (flag ? a : b) = 1.0;
    gl_FragColor = vec4(a, b, 0.0, 1.0);
}
