// GLSL 1.40 4.3.6 "Outputs": a vertex output that is an integer must be qualified flat: invalid.
#version 140
out uint id;
void main() { id = 1u; gl_Position = vec4(0.0); }
