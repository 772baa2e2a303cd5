// GLSL 1.50 4.3.8.1 "Input Layout Qualifiers": gl_FragCoord redeclared with origin_upper_left and pixel_center_integer: valid.
#version 150
layout(origin_upper_left, pixel_center_integer) in vec4 gl_FragCoord;
out vec4 color;
void main() { color = gl_FragCoord; }
