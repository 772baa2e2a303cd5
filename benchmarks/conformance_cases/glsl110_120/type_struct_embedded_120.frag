// GLSL 1.20 §4.1.8 Structures: embedded structure definitions are not supported.
// Expected: fail.
#version 120
struct Outer {
    struct Inner {
        float x;
    } inner;
};
uniform Outer o;
void main() {
    gl_FragColor = vec4(o.inner.x);
}
