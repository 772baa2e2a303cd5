// GLSL 1.30 6.1 "Function Definitions": a void function cannot return a value: invalid.
#version 130
out vec4 color;
void set() { color = vec4(1.0); return 1.0; }
void main() { set(); }
