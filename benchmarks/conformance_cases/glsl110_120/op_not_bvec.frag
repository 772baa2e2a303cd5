// GLSL 1.10 §5.9 Expressions: ! operates only on a Boolean expression; for a vector use the built-in not.
// Expected: fail.
#version 110
void main() {
    bvec2 b = bvec2(true, false);
    bvec2 c = !b;
    gl_FragColor = vec4(float(c.x));
}
