// GLSL 1.30 4.1.8 "Structures": member declarators may not contain qualifiers other than precision: invalid.
#version 130
struct S { const float x; };
out vec4 color;
void main() { color = vec4(1.0); }
