// GLSL 1.30 3.6 "Keywords": goto is reserved; using it is an error: invalid.
#version 130
out vec4 color;
void main() { int goto = 1; color = vec4(float(goto)); }
