// GLSL 1.10 §8.7 Texture Lookup Functions: texture2D takes a sampler2D; there is no overload for samplerCube.
// Expected: fail.
#version 110
uniform samplerCube env;
void main() {
    gl_FragColor = texture2D(env, vec2(0.5));
}
