// GLSL 1.50 4.3.4 "Inputs": fragment inputs that are integers must be qualified flat: invalid.
#version 150
in int id;
out vec4 color;
void main() { color = vec4(float(id)); }
