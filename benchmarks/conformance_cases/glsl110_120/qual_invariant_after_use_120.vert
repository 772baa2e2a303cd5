// GLSL 1.20 §4.6.1 The Invariant Qualifier: all uses of invariant must be at global scope and before any use of the variables declared invariant.
// Expected: fail.
#version 120
varying vec4 color;
void write() {
    color = vec4(1.0);
}
invariant color;
void main() {
    write();
    gl_Position = vec4(0.0);
}
