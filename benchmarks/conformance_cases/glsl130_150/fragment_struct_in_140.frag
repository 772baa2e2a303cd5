// GLSL 1.40 4.3.4 "Inputs": structures cannot be fragment inputs: invalid.
#version 140
struct S { float a; };
in S s;
out vec4 color;
void main() { color = vec4(s.a); }
