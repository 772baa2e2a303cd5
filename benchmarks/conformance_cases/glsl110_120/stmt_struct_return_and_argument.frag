// GLSL 1.10 §6.1 Function Definitions: structures are allowed as arguments and as the return type.
// Expected: pass.
#version 110
struct Light {
    vec3 color;
    float power;
};
Light dim(Light l) {
    l.power *= 0.5;
    return l;
}
void main() {
    Light l = dim(Light(vec3(1.0), 2.0));
    gl_FragColor = vec4(l.color * l.power, 1.0);
}
