// GLSL 1.30 4.3.3 "Constant Expressions": a built-in function call with constant arguments is a constant expression: valid.
#version 130
const float k = sin(1.0) + max(2.0, 3.0);
const int n = abs(-3);
float a[n];
out vec4 color;
void main() { a[0] = k; color = vec4(a[0]); }
