// GLSL 1.30 3.3 "Preprocessor": #error makes the shader ill-formed: invalid.
#version 130
#error this shader is ill-formed
out vec4 color;
void main() { color = vec4(1.0); }
