// GLSL 1.10 §4.1.8 Structures: member types must be already defined (there are no forward references).
// Expected: fail.
#version 110
struct Scene {
    Light key;
};
struct Light {
    float power;
};
void main() {
    gl_FragColor = vec4(1.0);
}
