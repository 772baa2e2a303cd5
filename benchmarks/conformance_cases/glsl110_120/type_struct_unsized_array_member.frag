// GLSL 1.10 §4.1.8 Structures: arrays in member declarators must have a size specified.
// Expected: fail.
#version 110
struct Light {
    float weights[];
};
uniform Light light;
void main() {
    gl_FragColor = vec4(light.weights[0]);
}
