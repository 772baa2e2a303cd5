// GLSL 1.50 4.3.6 "Outputs": matrices cannot be fragment outputs: invalid.
#version 150
out mat2 color;
void main() { color = mat2(1.0); }
