// GLSL 1.20 §4.1.9 Arrays: array type syntax float[5] declares arrays, also of structures.
// Expected: pass.
#version 120
struct P {
    float a;
};
void main() {
    float[3] w = float[3](1.0, 2.0, 3.0);
    P[2] ps = P[2](P(1.0), P(2.0));
    gl_Position = vec4(w[2] + ps[1].a);
}
