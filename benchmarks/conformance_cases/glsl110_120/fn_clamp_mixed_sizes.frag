// GLSL 1.10 §8.3 Common Functions: clamp takes (genType, genType, genType) or (genType, float, float); vec3 with vec2 bounds has no overload.
// Expected: fail.
#version 110
varying vec3 c;
void main() {
    gl_FragColor = vec4(clamp(c, vec2(0.0), vec2(1.0)), 1.0);
}
