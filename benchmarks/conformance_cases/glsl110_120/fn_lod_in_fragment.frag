// GLSL 1.10 §8.7 Texture Lookup Functions: the built-ins suffixed with Lod are allowed only in a vertex shader.
// Expected: fail.
#version 110
uniform sampler2D tex;
void main() {
    gl_FragColor = texture2DLod(tex, vec2(0.5), 0.0);
}
