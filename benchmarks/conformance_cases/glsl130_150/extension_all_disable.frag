// GLSL 1.50 3.3 "Preprocessor": #extension all : disable is the initial state: valid.
#version 150
#extension all : disable
out vec4 color;
void main() { color = vec4(1.0); }
