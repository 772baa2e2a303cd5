// GLSL 1.40 8.5 "Matrix Functions": 1.40 declares no determinant (1.50 adds it): invalid.
#version 140
uniform mat3 m;
out vec4 color;
void main() { color = vec4(determinant(m)); }
