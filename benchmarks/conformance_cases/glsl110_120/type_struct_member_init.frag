// GLSL 1.10 §4.1.8 Structures: member declarations cannot contain initializers.
// Expected: fail.
#version 110
struct Light {
    float power = 1.0;
};
void main() {
    Light l = Light(2.0);
    gl_FragColor = vec4(l.power);
}
