// GLSL 1.30 6.2 "Selection": case labels belong in a switch statement (grammar: case_label, semantic check for in switch): invalid.
#version 130
out vec4 color;
void main() { case 1: color = vec4(1.0); }
