// GLSL 1.50 4.1.10 "Implicit Conversions": uvec3 converts implicitly to vec3: valid.
#version 150
uniform uvec3 n;
out vec4 color;
void main() { vec3 v = n; color = vec4(v, 1.0); }
