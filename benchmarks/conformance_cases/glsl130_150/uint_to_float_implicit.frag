// GLSL 1.30 4.1.10 "Implicit Conversions": uint converts implicitly to float: valid.
#version 130
uniform uint n;
out vec4 color;
void main() { float f = n; color = vec4(f); }
