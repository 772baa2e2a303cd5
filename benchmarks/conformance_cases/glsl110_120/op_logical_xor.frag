// GLSL 1.10 §5.9 Expressions: ^^ is the logical exclusive or of two Booleans; not() negates a bvec.
// Expected: pass.
#version 110
uniform float a;
void main() {
    bool x = (a > 0.0) ^^ (a < 1.0);
    bvec2 n = not(bvec2(x, !x));
    gl_FragColor = vec4(float(n.x), float(n.y), 0.0, 1.0);
}
