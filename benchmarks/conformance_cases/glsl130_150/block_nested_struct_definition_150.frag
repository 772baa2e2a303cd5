// GLSL 1.50 4.3.7 "Interface Blocks": structure definitions cannot be nested inside a block: invalid.
#version 150
uniform Params { struct S { float a; } s; };
out vec4 color;
void main() { color = vec4(s.a); }
