// GLSL 1.10 §4.3 Type Qualifiers: out is no storage qualifier of a global in 1.10 (no #version: version 110, 3.3).
// Expected: fail.
out vec4 color;
void main() {
    color = vec4(1.0);
}
