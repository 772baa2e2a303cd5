// GLSL 1.10 §5.4.3 Structure Constructors: arguments in order and type of the members.
// Expected: pass.
#version 110
struct Light {
    vec3 color;
    float power;
};
void main() {
    Light l = Light(vec3(1.0), 0.5);
    gl_FragColor = vec4(l.color * l.power, 1.0);
}
