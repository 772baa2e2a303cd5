// GLSL 1.30 4.3.7 "Interpolation": more than one interpolation qualifier is an error: invalid.
#version 130
flat smooth out vec4 v;
void main() { v = vec4(1.0); gl_Position = v; }
