// GLSL 1.30 4.1.8 "Structures": a member S; without a declarator is an error (anonymous structures disallowed): invalid.
#version 130
struct S { float f; };
struct T { S; float g; };
out vec4 color;
void main() { color = vec4(1.0); }
