// GLSL 1.50 3.3 #extension require with GL_AMD_shader_trinary_minmax: min3, max3, mid3: valid.
#version 150
#extension GL_AMD_shader_trinary_minmax : require
uniform float a;
out vec4 color;
void main() { color = vec4(min3(a, 1.0, 2.0) + max3(a, 0.0, 1.0) + mid3(a, 0.0, 1.0)); }
