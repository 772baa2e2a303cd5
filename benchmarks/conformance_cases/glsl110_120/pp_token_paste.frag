// GLSL 1.10 §3.3 Preprocessor: there are no number sign based operators (no #, ##); ## in a macro body is no operator.
// Expected: fail.
#version 110
#define JOIN(a, b) a ## b
void main() {
    float JOIN(x, y) = 1.0;
    gl_FragColor = vec4(xy);
}
