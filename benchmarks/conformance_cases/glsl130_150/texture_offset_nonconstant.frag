// GLSL 1.30 8.7 "Texture Lookup Functions": the offset value must be a constant expression: invalid.
#version 130
uniform sampler2D s;
uniform ivec2 o;
out vec4 color;
void main() { color = textureOffset(s, vec2(0.5), o); }
