// GLSL 1.50 4.3.7 "Interface Blocks": a member of a block without instance name is global; redeclaring it is illegal: invalid.
#version 150
in Light { vec4 LightPos; vec3 LightColor; };
vec4 LightPos;
out vec4 color;
void main() { color = LightPos; }
