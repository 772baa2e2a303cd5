// GLSL 1.30 3.3 "Preprocessor": __VERSION__ substitutes 130: valid.
#version 130
#if __VERSION__ != 130
#error wrong __VERSION__
#endif
void main() { gl_Position = vec4(0.0); }
