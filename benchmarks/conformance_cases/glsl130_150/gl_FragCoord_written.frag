// GLSL 1.30 7.2 "Fragment Shader Special Variables": gl_FragCoord is an input: invalid.
#version 130
out vec4 color;
void main() { gl_FragCoord = vec4(0.0); color = vec4(1.0); }
