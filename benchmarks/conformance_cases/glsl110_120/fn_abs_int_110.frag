// GLSL 1.10 §8.3 Common Functions: abs is declared for genType (floats) only; there is no int overload before GLSL 1.30 and no implicit conversion in 1.10.
// Expected: fail.
#version 110
void main() {
    int i = abs(-2);
    gl_FragColor = vec4(float(i));
}
