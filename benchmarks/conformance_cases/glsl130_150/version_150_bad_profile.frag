// GLSL 1.50 3.3 "Preprocessor": a profile argument must be core or compatibility: invalid.
#version 150 embedded
out vec4 color;
void main() { color = vec4(1.0); }
