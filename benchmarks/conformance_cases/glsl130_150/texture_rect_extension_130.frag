// GLSL 1.30 3.3 #extension require with GL_ARB_texture_rectangle: sampler2DRect: valid.
#version 130
#extension GL_ARB_texture_rectangle : require
uniform sampler2DRect r;
out vec4 color;
void main() { color = texture2DRect(r, vec2(3.0)); }
