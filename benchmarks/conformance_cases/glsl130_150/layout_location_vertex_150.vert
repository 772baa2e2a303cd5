// GLSL 1.50 4.3.8.1 "Input Layout Qualifiers": vertex shaders do not have any input layout qualifiers: invalid.
#version 150
layout(location = 0) in vec4 position;
void main() { gl_Position = position; }
