// GLSL 1.30 4.1.8 "Structures": embedded structure definitions are not supported: invalid.
#version 130
struct Outer { struct Inner { float x; } inner; };
out vec4 color;
void main() { color = vec4(1.0); }
