// GLSL 1.30 3.3 "Preprocessor": an undefined name is allowed as the argument of defined: valid.
#version 130
#if defined(NOT_DEFINED_ANYWHERE) || defined NOT_DEFINED_EITHER
#error not taken
#endif
out vec4 color;
void main() { color = vec4(1.0); }
