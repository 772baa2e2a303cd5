// GLSL 1.10 §8.4 Geometric Functions: length returns a float; assigning it to a vec3 mixes types (5.8).
// Expected: fail.
#version 110
varying vec3 n;
void main() {
    vec3 l = length(n);
    gl_FragColor = vec4(l, 1.0);
}
