// GLSL 1.30 4.1.6 "Matrices" and 5.10: a mat2x3 times a vec2 is a vec3: valid.
#version 130
in vec2 p;
uniform mat2x3 m;
void main() { vec3 v = m * p; gl_Position = vec4(v, 1.0); }
