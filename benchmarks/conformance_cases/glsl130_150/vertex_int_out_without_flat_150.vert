// GLSL 1.50 4.3.6 "Outputs": vertex outputs may be integers; only fragment inputs must be flat (4.3.4): valid.
#version 150
out int id;
void main() { id = 1; gl_Position = vec4(0.0); }
