// GLSL 1.30 4.3.2 "Const": a const initializer must be a constant expression: invalid.
#version 130
uniform float u;
const float k = u;
out vec4 color;
void main() { color = vec4(k); }
