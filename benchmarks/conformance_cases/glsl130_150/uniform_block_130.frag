// GLSL 1.30 4.3.5 "Uniform": 1.30 has no uniform blocks (GLSL 1.40 4.3.5.1): invalid.
#version 130
uniform Params { float k; };
out vec4 color;
void main() { color = vec4(k); }
