// GLSL 1.10 §4.3 Type Qualifiers: only globals without a qualifier or with const may include initializers.
// Expected: fail.
#version 110
varying vec4 color = vec4(1.0);
void main() {
    gl_Position = vec4(0.0);
}
