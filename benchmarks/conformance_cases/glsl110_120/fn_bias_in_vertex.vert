// GLSL 1.10 §8.7 Texture Lookup Functions: the bias parameter is not accepted in a vertex shader.
// Expected: fail.
#version 110
uniform sampler2D tex;
void main() {
    gl_Position = texture2D(tex, vec2(0.5), 1.0);
}
