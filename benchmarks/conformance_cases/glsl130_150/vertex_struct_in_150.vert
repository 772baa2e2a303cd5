// GLSL 1.50 4.3.4 "Inputs": vertex inputs cannot be structures: invalid.
#version 150
struct S { vec4 p; };
in S s;
void main() { gl_Position = s.p; }
