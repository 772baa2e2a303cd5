// GLSL 1.50 5.5 "Vector Components": pos.z is illegal for a vec2: invalid.
#version 150
out vec4 color;
void main() { vec2 pos = vec2(1.0); color = vec4(pos.z); }
