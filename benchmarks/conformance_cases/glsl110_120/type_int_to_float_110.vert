// GLSL 1.10 §5.8 Assignments: an assignment compiles only if expression and l-value have the same type; there are no implicit conversions in 1.10.
// Expected: fail.
#version 110
void main() {
    float x = 2;
    gl_Position = vec4(x);
}
