// GLSL 1.10 §5.8 Assignments: %=, <<=, >>=, &=, |= and ^= are reserved for future use.
// Expected: fail.
#version 110
void main() {
    int r = 5;
    r |= 2;
    gl_FragColor = vec4(float(r));
}
