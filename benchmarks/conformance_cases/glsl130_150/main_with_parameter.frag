// GLSL 1.30 6.1 "Function Definitions": main takes no arguments and returns no value: invalid.
#version 130
out vec4 color;
void main(int x) { color = vec4(float(x)); }
