// GLSL 1.20 §4.1.10 Implicit Conversions: ivec2 converts implicitly to vec2.
// Expected: pass.
#version 120
void main() {
    vec2 v = ivec2(1, 2);
    gl_FragColor = vec4(v, 0.0, 1.0);
}
