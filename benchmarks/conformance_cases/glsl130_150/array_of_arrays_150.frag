// GLSL 1.50 4.1.9 "Arrays": only one-dimensional arrays may be declared (float a[5][3] is illegal): invalid.
#version 150
out vec4 color;
void main() { float a[5][3]; a[0][0] = 1.0; color = vec4(a[0][0]); }
