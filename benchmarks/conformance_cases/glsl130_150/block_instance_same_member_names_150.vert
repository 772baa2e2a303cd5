// GLSL 1.50 4.3.6 "Outputs": an instance name allows an input and an output of the same name: valid.
#version 150
in vec4 Color;
out Data { vec4 Color; } outData;
void main() { outData.Color = Color; gl_Position = vec4(0.0); }
