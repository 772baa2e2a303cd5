// GLSL 1.30 4.3.2 "Const": const variables must be initialized when declared: invalid.
#version 130
const float k;
out vec4 color;
void main() { color = vec4(k); }
