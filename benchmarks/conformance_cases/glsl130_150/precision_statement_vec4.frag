// GLSL 1.30 4.5.3 "Default Precision Qualifiers": the type of a precision statement can be int or float; any other type is an error: invalid.
#version 130
precision mediump vec4;
out vec4 color;
void main() { color = vec4(1.0); }
