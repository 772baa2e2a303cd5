// GLSL 1.30 4.3.5 "Uniform": uniform variables are read-only: invalid.
#version 130
uniform float k;
out vec4 color;
void main() { k = 2.0; color = vec4(k); }
