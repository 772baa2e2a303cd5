// GLSL 1.30 5.4.1 "Conversion and Scalar Constructors": int(bool) and uint(bool) convert: valid.
#version 130
uniform bool b;
out vec4 color;
void main() { int i = int(b); uint u = uint(b); color = vec4(float(i) + float(u)); }
