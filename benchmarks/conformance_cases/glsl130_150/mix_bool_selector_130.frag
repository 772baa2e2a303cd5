// GLSL 1.30 8.3 "Common Functions": mix with a bool selector: valid.
#version 130
uniform vec4 a;
uniform vec4 b;
out vec4 color;
void main() { color = mix(a, b, bvec4(true, false, true, false)); }
