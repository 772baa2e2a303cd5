// GLSL 1.30 4.3.6 "Outputs": a vertex output that is an integer must be qualified flat: invalid.
#version 130
out int id;
void main() { id = 1; gl_Position = vec4(0.0); }
