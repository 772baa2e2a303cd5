// GLSL 1.50 4.3.6 "Outputs": fragment outputs can be unsigned integers: valid.
#version 150
out uint luminosity;
void main() { luminosity = 7u; }
