// GLSL 1.50 6.2 "Selection": it is an error to have no statement between a label and the end of the switch: invalid.
#version 150
uniform int mode;
out vec4 color;
void main() { float v = 0.0; switch (mode) { case 0: v = 1.0; break; default: } color = vec4(v); }
