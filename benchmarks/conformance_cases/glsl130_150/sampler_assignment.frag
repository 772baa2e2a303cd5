// GLSL 1.30 4.1.7 "Samplers": samplers cannot be treated as l-values: invalid.
#version 130
uniform sampler2D a;
uniform sampler2D b;
out vec4 color;
void main() { a = b; color = texture(a, vec2(0.5)); }
