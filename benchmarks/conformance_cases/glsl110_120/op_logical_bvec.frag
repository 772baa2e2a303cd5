// GLSL 1.10 §5.9 Expressions: && operates only on two Boolean expressions, not on bvec2.
// Expected: fail.
#version 110
uniform vec2 a;
void main() {
    bvec2 b = bvec2(a.x > 0.0, a.y > 0.0);
    bvec2 c = b && b;
    gl_FragColor = vec4(float(c.x));
}
