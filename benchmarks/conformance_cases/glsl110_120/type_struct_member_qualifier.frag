// GLSL 1.10 §4.1.8 Structures: member declarators do not contain any qualifiers.
// Expected: fail.
#version 110
struct Light {
    const float power;
};
uniform Light light;
void main() {
    gl_FragColor = vec4(light.power);
}
