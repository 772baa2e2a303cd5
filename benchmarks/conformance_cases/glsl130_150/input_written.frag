// GLSL 1.30 4.3.4 "Inputs": input variables may not be written: invalid.
#version 130
in vec2 uv;
out vec4 color;
void main() { uv = vec2(0.0); color = vec4(uv, 0.0, 1.0); }
