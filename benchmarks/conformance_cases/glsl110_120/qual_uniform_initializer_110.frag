// GLSL 1.10 §4.3 Type Qualifiers: only globals without a qualifier or with const may include initializers (uniform initializers are GLSL 1.20).
// Expected: fail.
#version 110
uniform vec4 tint = vec4(1.0);
void main() {
    gl_FragColor = tint;
}
