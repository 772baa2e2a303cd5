// GLSL 1.40 8.5 "Matrix Functions": inverse is new in 1.40: valid.
#version 140
uniform mat3 m;
out vec4 color;
void main() { color = vec4(inverse(m)[0], 1.0); }
