// GLSL 1.20 §8.3 Common Functions: abs, sign, floor, ceil, fract, mod, min, max, clamp, mix, step, smoothstep; round and trunc are GLSL 1.30.
// Expected: fail.
#version 120
varying float x;
void main() {
    gl_FragColor = vec4(round(x), trunc(x), 0.0, 1.0);
}
