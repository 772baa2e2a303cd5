// GLSL 1.20 §8.7 Texture Lookup Functions: the built-ins suffixed with Lod are allowed only in a vertex shader.
// Expected: fail.
#version 120
uniform samplerCube env;
void main() {
    gl_FragColor = textureCubeLod(env, vec3(1.0), 0.0);
}
