// GLSL 1.30 3.3 "Preprocessor": ## concatenates two tokens (added in 1.30): valid.
#version 130
#define CAT(a, b) a ## b
out vec4 color;
void main() { float CAT(va, lue) = 0.5; color = vec4(value); }
