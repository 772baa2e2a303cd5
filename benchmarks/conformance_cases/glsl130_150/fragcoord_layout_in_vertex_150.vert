// GLSL 1.50 4.3.8.1 "Input Layout Qualifiers": gl_FragCoord is only predeclared in fragment shaders; redeclaring it elsewhere is illegal: invalid.
#version 150
layout(origin_upper_left) in vec4 gl_FragCoord;
void main() { gl_Position = vec4(0.0); }
