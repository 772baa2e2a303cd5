// GLSL 1.30 3.3 "Preprocessor": #version must occur before anything else: invalid.
out vec4 color;
#version 130
void main() { color = vec4(1.0); }
