// GLSL 1.30 5.10 "Vector and Matrix Operations": a mat2x3 (2 columns) cannot multiply a vec3: invalid.
#version 130
in vec3 p;
uniform mat2x3 m;
void main() { vec3 v = m * p; gl_Position = vec4(v, 1.0); }
