// GLSL 1.10 §8.7 Texture Lookup Functions: textureCube takes a vec3 direction.
// Expected: fail.
#version 110
uniform samplerCube env;
void main() {
    gl_FragColor = textureCube(env, vec2(0.5));
}
