// GLSL 1.10 §8.4 Geometric Functions: cross is declared for vec3 only.
// Expected: fail.
#version 110
void main() {
    vec2 c = cross(vec2(1.0, 0.0), vec2(0.0, 1.0));
    gl_FragColor = vec4(c, 0.0, 1.0);
}
