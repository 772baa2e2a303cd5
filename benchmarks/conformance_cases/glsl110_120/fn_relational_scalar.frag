// GLSL 1.10 §8.6 Vector Relational Functions: lessThan and the others take vectors (vec, ivec), not scalars.
// Expected: fail.
#version 110
void main() {
    bool b = lessThan(1.0, 2.0);
    gl_FragColor = vec4(float(b));
}
