// GLSL 1.50 3.3 "Preprocessor": require gives an error if all is specified: invalid.
#version 150
#extension all : require
out vec4 color;
void main() { color = vec4(1.0); }
