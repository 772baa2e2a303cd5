// GLSL 1.10 §8.7 Texture Lookup Functions: shadow2D takes a vec3 coordinate; a vec2 has no overload.
// Expected: fail.
#version 110
uniform sampler2DShadow depth;
void main() {
    gl_FragColor = shadow2D(depth, vec2(0.5));
}
