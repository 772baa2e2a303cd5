// GLSL 1.30 5.4.4 "Array Constructors" and 4.1.9: array constructors and length(): valid.
#version 130
out vec4 color;
void main() { float a[3] = float[3](1.0, 2.0, 3.0); float b[] = float[](4.0, 5.0); color = vec4(float(a.length() + b.length()) + a[1] + b[0]); }
