// GLSL 1.30 5.4.2 "Vector and Matrix Constructors": it is an error to provide arguments beyond the last used one: invalid.
#version 130
out vec4 color;
void main() { vec2 v = vec2(1.0, 2.0, 3.0); color = vec4(v, 0.0, 1.0); }
