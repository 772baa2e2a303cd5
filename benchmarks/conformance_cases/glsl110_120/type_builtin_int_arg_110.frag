// GLSL 1.10 §8 Built-in Functions: sin is declared for genType (float, vec2, vec3, vec4) only, and 1.10 has no implicit conversions.
// Expected: fail.
#version 110
void main() {
    gl_FragColor = vec4(sin(1));
}
