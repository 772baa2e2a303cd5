// GLSL 1.30 3.6 "Keywords": input is reserved for future use; using it is an error: invalid.
#version 130
out vec4 color;
void main() { float input = 1.0; color = vec4(input); }
