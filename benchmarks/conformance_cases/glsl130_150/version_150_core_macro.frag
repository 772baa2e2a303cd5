// GLSL 1.50 3.3 "Preprocessor": all implementations define GL_core_profile as 1: valid.
#version 150
#if !defined(GL_core_profile) || GL_core_profile != 1
#error GL_core_profile must be defined
#endif
out vec4 color;
void main() { color = vec4(1.0); }
