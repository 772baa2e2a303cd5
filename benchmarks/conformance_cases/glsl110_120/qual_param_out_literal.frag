// GLSL 1.10 §6.1.1 Function Calling Conventions: an out or inout argument must be an l-value; a literal is none.
// Expected: fail.
#version 110
void set(out float x) {
    x = 1.0;
}
void main() {
    set(2.0);
    gl_FragColor = vec4(1.0);
}
