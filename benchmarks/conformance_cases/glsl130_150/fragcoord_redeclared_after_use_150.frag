// GLSL 1.50 4.3.8.1 "Input Layout Qualifiers": the first redeclaration of gl_FragCoord must appear before any use: invalid.
#version 150
out vec4 color;
vec4 early() { return gl_FragCoord; }
layout(origin_upper_left) in vec4 gl_FragCoord;
void main() { color = early(); }
