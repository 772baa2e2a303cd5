// GLSL 1.50 4.3.3 "Constant Expressions": the length of a constant array is a constant expression: valid.
#version 150
const float w[3] = float[3](0.25, 0.5, 0.25);
float copy[w.length()];
out vec4 color;
void main() { copy[0] = w[0]; color = vec4(copy[0]); }
