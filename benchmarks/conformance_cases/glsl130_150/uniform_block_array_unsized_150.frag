// GLSL 1.50 4.3.7 "Interface Blocks": uniform block array declarations must specify an array size: invalid.
#version 150
uniform Transform { mat4 m; } transforms[];
out vec4 color;
void main() { color = transforms[0].m[0]; }
