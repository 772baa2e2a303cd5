// GLSL 1.10 §8.9 Noise Functions: the noise functions are available to fragment and vertex shaders.
// Expected: pass.
#version 110
attribute vec4 p;
void main() {
    gl_Position = noise4(p) + vec4(noise2(p.xy), noise3(p.xyz).xy);
}
