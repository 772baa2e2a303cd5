// GLSL 1.10 §5.5 Vector Components: xyzw, rgba and stpq selections, repeated and reordered on the right of an assignment, non-repeated on the left.
// Expected: pass.
#version 110
void main() {
    vec4 v = vec4(0.1, 0.2, 0.3, 0.4);
    vec4 c = v.wzyx + v.rrgg + v.stpq;
    c.zy = v.xx;
    gl_FragColor = c;
}
