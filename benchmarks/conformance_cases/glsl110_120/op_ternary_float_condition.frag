// GLSL 1.10 §5.9 Expressions: the first expression of ?: must result in a scalar Boolean.
// Expected: fail.
#version 110
uniform float f;
void main() {
    gl_FragColor = vec4(f ? 1.0 : 0.0);
}
