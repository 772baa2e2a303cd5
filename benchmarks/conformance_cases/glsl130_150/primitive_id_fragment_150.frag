// GLSL 1.50 7.2 "Fragment Shader Special Variables": gl_PrimitiveID is a fragment input: valid.
#version 150
out vec4 color;
void main() { color = vec4(float(gl_PrimitiveID)); }
