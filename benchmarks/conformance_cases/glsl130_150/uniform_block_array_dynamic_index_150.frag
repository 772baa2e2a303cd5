// GLSL 1.50 4.3.7 "Interface Blocks": indexes into a uniform block array must be integral constant expressions: invalid.
#version 150
uniform int which;
uniform Transform { mat4 m; } transforms[4];
out vec4 color;
void main() { color = transforms[which].m[0]; }
