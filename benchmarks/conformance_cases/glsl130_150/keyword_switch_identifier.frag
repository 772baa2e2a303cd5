// GLSL 1.30 3.6 "Keywords": switch is a keyword and cannot be used for any other purpose: invalid.
#version 130
out vec4 color;
void main() { float switch = 1.0; color = vec4(switch); }
