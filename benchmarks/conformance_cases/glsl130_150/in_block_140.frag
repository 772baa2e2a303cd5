// GLSL 1.40 4.3.5.1 "Uniform Blocks": blocks are only allowed for uniforms; all other uses are reserved: invalid.
#version 140
in Inputs { vec4 c; };
out vec4 color;
void main() { color = c; }
