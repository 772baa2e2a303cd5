// GLSL 1.10 §4.1.9 Arrays: a declared size must be an integral constant expression (4.3.3); a uniform is not one.
// Expected: fail.
#version 110
uniform int count;
void main() {
    float weights[count];
    weights[0] = 1.0;
    gl_FragColor = vec4(weights[0]);
}
