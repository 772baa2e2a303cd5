// GLSL 1.30 6.2 "Selection": more than one default is an error: invalid.
#version 130
uniform int mode;
out vec4 color;
void main() { float v = 0.0; switch (mode) { default: v = 1.0; break; case 1: v = 3.0; break; default: v = 2.0; } color = vec4(v); }
