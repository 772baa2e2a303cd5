// GLSL 1.10 §4.2 Scoping: a name must be declared before it is used; nothing declares brightness.
// Expected: fail.
#version 110
void main() {
    gl_FragColor = vec4(brightness);
}
