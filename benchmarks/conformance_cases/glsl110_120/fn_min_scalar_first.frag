// GLSL 1.10 §8.3 Common Functions: min is declared as min(genType, genType) and min(genType, float); there is no min(float, vec3).
// Expected: fail.
#version 110
void main() {
    vec3 v = min(0.5, vec3(1.0));
    gl_FragColor = vec4(v, 1.0);
}
