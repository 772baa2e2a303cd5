// GLSL 1.20 §5.7 Structure and Array Operations: == and = operate on explicitly sized arrays of the same size and type.
// Expected: pass.
#version 120
uniform float a[2];
void main() {
    float b[2];
    b = a;
    gl_FragColor = vec4(a == b ? 1.0 : 0.0);
}
