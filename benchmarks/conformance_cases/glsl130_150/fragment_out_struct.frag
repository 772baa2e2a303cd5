// GLSL 1.30 4.3.6 "Outputs": structures cannot be fragment outputs: invalid.
#version 130
struct S { vec4 c; };
out S color;
void main() { color.c = vec4(1.0); }
