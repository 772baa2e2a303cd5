// GLSL 1.50 4.3.7 "Interface Blocks": deprecated varying in a block is illegal: invalid.
#version 150
in Material { varying vec2 TexCoord2; };
out vec4 color;
void main() { color = vec4(TexCoord2, 0.0, 1.0); }
