// GLSL 1.10 §5.5 Vector Components: a swizzle selects at most 4 components.
// Expected: fail.
#version 110
void main() {
    vec4 v = vec4(1.0);
    gl_FragColor = vec4(v.xyzwx);
}
