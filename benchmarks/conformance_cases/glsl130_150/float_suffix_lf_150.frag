// GLSL 1.50 4.1.4 "Floats": the only floating suffixes are f and F (lf is GLSL 4.00): invalid.
#version 150
out vec4 color;
void main() { float a = 1.5lf; color = vec4(a); }
