// GLSL 1.10 §5.5 Vector Components: the component names of one selection must come from the same set (xyzw, rgba or stpq).
// Expected: fail.
#version 110
void main() {
    vec4 c = vec4(1.0);
    gl_FragColor = vec4(c.xg, 0.0, 1.0);
}
