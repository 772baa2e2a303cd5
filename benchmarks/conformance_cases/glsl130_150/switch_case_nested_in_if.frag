// GLSL 1.30 6.2 "Selection": no case or default labels can be nested inside other flow control within their switch: invalid.
#version 130
uniform int mode;
out vec4 color;
void main() { float v = 0.0; switch (mode) { case 0: if (v > 0.0) { case 1: v = 1.0; } break; } color = vec4(v); }
