// GLSL 1.10 §5.8 Assignments: no implicit int to float conversion (a shader without #version is 1.10).
// Expected: fail.
void main() {
    vec4 p = vec4(1.0);
    p.x = 1;
    gl_Position = p;
}
