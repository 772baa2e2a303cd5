// GLSL 1.30 4.1.4 "Floats": a floating-constant may end in the suffix f or F: valid.
#version 130
out vec4 color;
void main() { float a = 1.5f; float b = 2.0E-1F; color = vec4(a, b, 0.0, 1.0); }
