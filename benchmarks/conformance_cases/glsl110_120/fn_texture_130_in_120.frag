// GLSL 1.20 §8.7 Texture Lookup Functions: the lookups are texture1D/2D/3D/Cube and shadow1D/2D; the overloaded texture() is GLSL 1.30.
// Expected: fail.
#version 120
uniform sampler2D tex;
void main() {
    gl_FragColor = texture(tex, vec2(0.5));
}
