// GLSL 1.10 §8.7 Texture Lookup Functions: texture2DLod and textureCubeLod in a vertex shader.
// Expected: pass.
#version 110
uniform sampler2D tex;
uniform samplerCube env;
void main() {
    gl_Position = texture2DLod(tex, vec2(0.5), 0.0) + textureCubeLod(env, vec3(1.0), 1.0);
}
