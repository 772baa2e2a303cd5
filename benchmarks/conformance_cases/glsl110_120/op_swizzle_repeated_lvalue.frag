// GLSL 1.10 §5.8 Assignments: swizzles with repeated fields cannot be l-values.
// Expected: fail.
#version 110
void main() {
    vec4 c = vec4(0.0);
    c.xx = vec2(1.0);
    gl_FragColor = c;
}
