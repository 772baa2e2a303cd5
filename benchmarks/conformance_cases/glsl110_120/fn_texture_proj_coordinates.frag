// GLSL 1.10 §8.7 Texture Lookup Functions: texture2DProj takes a vec3 or vec4 coordinate; a vec2 has no overload.
// Expected: fail.
#version 110
uniform sampler2D tex;
void main() {
    gl_FragColor = texture2DProj(tex, vec2(0.5));
}
