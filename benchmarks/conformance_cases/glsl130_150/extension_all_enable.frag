// GLSL 1.50 3.3 "Preprocessor": enable gives an error on the #extension if all is specified: invalid.
#version 150
#extension all : enable
out vec4 color;
void main() { color = vec4(1.0); }
