// GLSL 1.50 3.3 "Preprocessor": the profile argument may be core: valid.
#version 150 core
out vec4 color;
void main() { color = vec4(1.0); }
