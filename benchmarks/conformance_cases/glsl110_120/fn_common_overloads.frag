// GLSL 1.10 §8.3 Common Functions: the genType-with-float overloads of min, max, clamp, mix, step and smoothstep.
// Expected: pass.
#version 110
varying vec3 c;
void main() {
    vec3 a = min(c, 0.5) + max(c, 0.1) + clamp(c, 0.0, 1.0) + mix(c, vec3(1.0), 0.5);
    vec3 b = step(0.5, c) + smoothstep(0.0, 1.0, c) + mod(c, 2.0);
    gl_FragColor = vec4(a + b, 1.0);
}
