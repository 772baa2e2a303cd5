// GLSL 1.30 6.2 "Selection": a case label is a constant-expression: invalid.
#version 130
uniform int mode;
uniform int other;
out vec4 color;
void main() { float v = 0.0; switch (mode) { case other: v = 1.0; break; } color = vec4(v); }
