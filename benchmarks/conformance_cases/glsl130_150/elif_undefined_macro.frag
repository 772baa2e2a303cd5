// GLSL 1.50 3.3 "Preprocessor": it is an error to use #elif on expressions containing undefined macro names: invalid.
#version 150
#if 0
#elif UNDEFINED_NAME > 1
#endif
out vec4 color;
void main() { color = vec4(1.0); }
