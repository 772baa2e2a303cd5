// GLSL 1.10 §4.1.7 Samplers: a sampler may be a function parameter.
// Expected: pass.
#version 110
uniform sampler2D tex;
vec4 fetch(sampler2D s, vec2 uv) {
    return texture2D(s, uv);
}
void main() {
    gl_FragColor = fetch(tex, vec2(0.5));
}
