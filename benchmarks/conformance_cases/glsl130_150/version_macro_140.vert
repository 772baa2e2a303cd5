// GLSL 1.40 3.3 "Preprocessor": __VERSION__ substitutes 140: valid.
#version 140
#if __VERSION__ != 140
#error wrong __VERSION__
#endif
void main() { gl_Position = vec4(0.0); }
