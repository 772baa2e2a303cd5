// GLSL 1.50 4.3.8.3 "Uniform Block Layout Qualifiers": layout qualifiers are not for non-block uniform declarations: invalid.
#version 150
layout(std140) uniform vec4 tint;
out vec4 color;
void main() { color = tint; }
