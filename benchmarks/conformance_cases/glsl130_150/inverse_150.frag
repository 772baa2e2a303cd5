// GLSL 1.50 8.5 "Matrix Functions": determinant and inverse (new in 1.50), outerProduct, transpose: valid.
#version 150
uniform mat3 m;
out vec4 color;
void main() { mat3 i = inverse(m) * transpose(m); float d = determinant(m); mat2x3 o = outerProduct(vec3(1.0), vec2(1.0)); color = vec4(i[0] + o[1], d); }
