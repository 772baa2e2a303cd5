// GLSL 1.50 4.3.8.1 layouts of gl_FragCoord, brought to 1.30 by #extension GL_ARB_fragment_coord_conventions : require: valid.
#version 130
#extension GL_ARB_fragment_coord_conventions : require
layout(origin_upper_left) in vec4 gl_FragCoord;
out vec4 color;
void main() { color = gl_FragCoord; }
