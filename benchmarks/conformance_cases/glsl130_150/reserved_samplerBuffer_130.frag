// GLSL 1.30 3.6 "Keywords": samplerBuffer is reserved in 1.30 (a type from 1.40): invalid.
#version 130
uniform samplerBuffer tex;
out vec4 color;
void main() { color = vec4(1.0); }
