// GLSL 1.10 §8.3 Common Functions: mix takes genType or float as its third argument; there is no Boolean overload (added in GLSL 4.50).
// Expected: fail.
#version 110
void main() {
    gl_FragColor = vec4(mix(vec2(0.0), vec2(1.0), bvec2(true, false)), 0.0, 1.0);
}
