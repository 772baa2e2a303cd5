// GLSL 1.20 §4.7 Order of Qualification: the invariant qualifier must come before the storage qualifier.
// Expected: fail.
#version 120
varying invariant vec4 color;
void main() {
    color = vec4(1.0);
    gl_Position = vec4(0.0);
}
