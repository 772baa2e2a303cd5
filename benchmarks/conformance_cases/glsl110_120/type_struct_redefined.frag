// GLSL 1.10 §4.2 Scoping: a name cannot be re-declared in the same scope; a second struct Light is one.
// Expected: fail.
#version 110
struct Light {
    float power;
};
struct Light {
    vec3 color;
};
void main() {
    gl_FragColor = vec4(1.0);
}
