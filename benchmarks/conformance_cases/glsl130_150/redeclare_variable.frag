// GLSL 1.30 3.7 "Identifiers" and 4.2: it is an error to redeclare a variable in the same scope: invalid.
#version 130
out vec4 color;
void main() { float a = 1.0; float a = 2.0; color = vec4(a); }
