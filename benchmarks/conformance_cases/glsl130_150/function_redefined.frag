// GLSL 1.30 6.1 "Function Definitions": a function may be defined (have a body) only once: invalid.
#version 130
out vec4 color;
float f() { return 1.0; }
float f() { return 2.0; }
void main() { color = vec4(f()); }
