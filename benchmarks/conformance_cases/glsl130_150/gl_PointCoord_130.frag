// GLSL 1.30 7.2 "Fragment Shader Special Variables": gl_PointCoord and gl_FrontFacing: valid.
#version 130
out vec4 color;
void main() { color = vec4(gl_PointCoord, gl_FrontFacing ? 1.0 : 0.0, 1.0); }
