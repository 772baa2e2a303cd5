// GLSL 1.30 4.3.3 "Constant Expressions": calls to user-defined functions cannot form constant expressions: invalid.
#version 130
float one() { return 1.0; }
const float k = one();
out vec4 color;
void main() { color = vec4(k); }
