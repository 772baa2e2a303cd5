// GLSL 1.50 4.1.10 "Implicit Conversions": int does not convert implicitly to uint: invalid.
#version 150
uniform int n;
out vec4 color;
void main() { uint u = n; color = vec4(float(u)); }
