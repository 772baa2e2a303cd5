// GLSL 1.50 4.3.4 "Inputs": fragment inputs can be structures of floats: valid.
#version 150
struct S { float a; vec2 b; };
in S s;
out vec4 color;
void main() { color = vec4(s.a, s.b, 1.0); }
