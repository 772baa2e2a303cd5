// GLSL 1.50 4.3.8.2 "Output Layout Qualifiers": vertex and fragment shaders cannot have output layout qualifiers: invalid.
#version 150
layout(location = 0) out vec4 color;
void main() { color = vec4(1.0); }
