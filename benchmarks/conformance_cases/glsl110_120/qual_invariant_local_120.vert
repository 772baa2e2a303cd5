// GLSL 1.20 §4.6.1 The Invariant Qualifier: all uses of invariant must be at the global scope.
// Expected: fail.
#version 120
void main() {
    invariant gl_Position;
    gl_Position = vec4(0.0);
}
