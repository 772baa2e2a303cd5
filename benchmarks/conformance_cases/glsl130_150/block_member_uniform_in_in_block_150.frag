// GLSL 1.50 4.3.7 "Interface Blocks": uniform float Atten in an in block is illegal, mismatched interfaces: invalid.
#version 150
in Material { smooth in vec4 Color1; uniform float Atten; };
out vec4 color;
void main() { color = Color1 * Atten; }
