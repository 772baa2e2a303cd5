// GLSL 1.30 3.3 #extension require with GL_ARB_shader_texture_lod: texture2DLod in a fragment shader: valid.
#version 130
#extension GL_ARB_shader_texture_lod : require
uniform sampler2D s;
out vec4 color;
void main() { color = texture2DLod(s, vec2(0.5), 1.0) + texture2DGradARB(s, vec2(0.5), vec2(0.1), vec2(0.1)); }
