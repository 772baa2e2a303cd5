// GLSL 1.10 §5.4.3 Structure Constructors: the arguments must match the members in number and type.
// Expected: fail.
#version 110
struct Light {
    vec3 color;
    float power;
};
void main() {
    Light l = Light(vec3(1.0));
    gl_FragColor = vec4(l.color, 1.0);
}
