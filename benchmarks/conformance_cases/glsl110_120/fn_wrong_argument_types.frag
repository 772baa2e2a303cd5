// GLSL 1.10 §8.4 Geometric Functions: dot takes two arguments of the same genType; vec2 with vec3 has no overload.
// Expected: fail.
#version 110
void main() {
    float d = dot(vec2(1.0), vec3(1.0));
    gl_FragColor = vec4(d);
}
