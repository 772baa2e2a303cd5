// GLSL 1.30 3.3 "Preprocessor": it is an error to use #if on expressions containing undefined macro names: invalid.
#version 130
#if NOT_DEFINED_ANYWHERE
#endif
out vec4 color;
void main() { color = vec4(1.0); }
