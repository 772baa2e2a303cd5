// GLSL 1.10 §4.1.8 Structures: member declarators can contain arrays sized by integral constant expressions; structs nest once defined.
// Expected: pass.
#version 110
const int N = 3;
struct Light {
    vec3 color;
};
struct Scene {
    Light lights[N];
    float weights[N + 1];
};
uniform Scene scene;
void main() {
    gl_FragColor = vec4(scene.lights[2].color * scene.weights[3], 1.0);
}
