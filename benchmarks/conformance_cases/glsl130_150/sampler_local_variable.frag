// GLSL 1.30 4.1.7 "Samplers": samplers can only be declared as function parameters or uniforms: invalid.
#version 130
uniform sampler2D tex;
out vec4 color;
void main() { sampler2D s; color = vec4(1.0); }
