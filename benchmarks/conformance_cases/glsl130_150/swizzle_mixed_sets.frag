// GLSL 1.50 5.5 "Vector Components": component names of one selection must come from one set (v4.xgba is illegal): invalid.
#version 150
out vec4 color;
void main() { vec4 v4 = vec4(1.0); color = v4.xgba; }
