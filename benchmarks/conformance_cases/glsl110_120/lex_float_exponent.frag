// GLSL 1.10 §4.1.4 Floats: a floating constant may be digits with an exponent and no decimal point (1e2) or a fraction without leading digits (.5).
// Expected: pass.
void main() {
    gl_FragColor = vec4(1e2 * .5e-2, .25, 2., 1E+0);
}
