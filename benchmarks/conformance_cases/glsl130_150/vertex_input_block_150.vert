// GLSL 1.50 4.3.7 "Interface Blocks": it is illegal to have an input block in a vertex shader: invalid.
#version 150
in Attributes { vec4 position; };
void main() { gl_Position = position; }
