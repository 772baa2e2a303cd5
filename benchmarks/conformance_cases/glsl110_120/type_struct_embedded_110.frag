// GLSL 1.10 §4.1.8 Structures: a member may be an embedded struct definition with a declarator; its name is scoped at the level of the outer struct.
// Expected: pass.
#version 110
struct Outer {
    struct Inner {
        float x;
    } inner;
    float y;
};
void main() {
    Inner i = Inner(1.0);
    Outer o = Outer(i, 2.0);
    gl_FragColor = vec4(o.inner.x, o.y, 0.0, 1.0);
}
