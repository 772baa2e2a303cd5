// GLSL 1.10 §8.7 Texture Lookup Functions: texture2DGradARB belongs to GL_ARB_shader_texture_lod; without the #extension the name is undeclared.
// Expected: fail.
#version 110
uniform sampler2D tex;
varying vec2 uv;
void main() {
    gl_FragColor = texture2DGradARB(tex, uv, dFdx(uv), dFdy(uv));
}
