// GLSL 1.30 4.1.10 "Implicit Conversions": int does not convert implicitly to uint: invalid.
#version 130
out vec4 color;
void main() { uint u = 1; color = vec4(float(u)); }
