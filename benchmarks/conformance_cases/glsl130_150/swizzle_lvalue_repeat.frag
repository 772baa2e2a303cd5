// GLSL 1.50 5.5 "Vector Components": pos.xx = vec2(3.0, 4.0) is illegal, x used twice: invalid.
#version 150
out vec4 color;
void main() { vec2 pos = vec2(1.0); pos.xx = vec2(3.0, 4.0); color = vec4(pos, 0.0, 1.0); }
