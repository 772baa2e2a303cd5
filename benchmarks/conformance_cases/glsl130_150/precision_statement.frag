// GLSL 1.30 4.5.3 "Default Precision Qualifiers": precision statements for float and int: valid.
#version 130
precision mediump float;
precision highp int;
out vec4 color;
void main() { lowp float a = 0.5; color = vec4(a); }
