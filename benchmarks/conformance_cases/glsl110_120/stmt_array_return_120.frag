// GLSL 1.20 §6.1 Function Definitions: arrays are allowed as arguments and as the return type (with the array type syntax float[2]).
// Expected: pass.
#version 120
float[2] pair() {
    return float[2](1.0, 2.0);
}
void main() {
    float a[2] = pair();
    gl_FragColor = vec4(a[0], a[1], 0.0, 1.0);
}
