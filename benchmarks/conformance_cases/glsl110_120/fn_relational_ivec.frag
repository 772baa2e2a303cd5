// GLSL 1.10 §8.6 Vector Relational Functions: lessThan, equal and notEqual on ivec and bvec, any and all on the result.
// Expected: pass.
#version 110
uniform ivec2 a;
uniform bvec2 b;
void main() {
    bvec2 l = lessThan(a, ivec2(3));
    bvec2 e = equal(b, bvec2(true));
    bvec2 n = notEqual(a, ivec2(0));
    gl_FragColor = vec4(float(any(l)), float(all(e)), float(any(n)), 1.0);
}
