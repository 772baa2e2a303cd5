// GLSL 1.30 4.2 "Scoping": a nested scope may hide a name of an outer one: valid.
#version 130
out vec4 color;
void main() { float a = 1.0; { float a = 2.0; color = vec4(a); } color += vec4(a); }
