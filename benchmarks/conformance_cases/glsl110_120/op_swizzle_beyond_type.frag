// GLSL 1.10 §5.5 Vector Components: it is illegal to access components beyond those declared for the vector type (z of a vec2).
// Expected: fail.
#version 110
void main() {
    vec2 v = vec2(1.0);
    gl_FragColor = vec4(v.z);
}
