// GLSL 1.10 §4.1.8 Structures: structures must have at least one member declaration.
// Expected: fail.
#version 110
struct Empty {
};
void main() {
    gl_FragColor = vec4(1.0);
}
