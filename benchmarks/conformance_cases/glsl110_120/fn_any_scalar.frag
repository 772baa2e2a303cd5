// GLSL 1.10 §8.6 Vector Relational Functions: any and all take a bvec; there is no scalar bool overload.
// Expected: fail.
#version 110
uniform float a;
void main() {
    gl_FragColor = vec4(any(a > 0.5) ? 1.0 : 0.0);
}
