// GLSL 1.30 3.6 "Keywords": layout is no keyword of 1.30 (1.40 adds it), so a layout declaration is a syntax error: invalid.
#version 130
layout(origin_upper_left) in vec4 gl_FragCoord;
out vec4 color;
void main() { color = gl_FragCoord; }
