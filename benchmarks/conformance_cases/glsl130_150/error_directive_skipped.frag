// GLSL 1.30 3.3 "Preprocessor": #if, #else operate as in C++: an #error in a group not taken is skipped: valid.
#version 130
#if 0
#error not taken
#endif
out vec4 color;
void main() { color = vec4(1.0); }
