// GLSL 1.50 7.2 "Fragment Shader Special Variables": gl_Layer is no fragment input in 1.50: invalid.
#version 150
out vec4 color;
void main() { color = vec4(float(gl_Layer)); }
