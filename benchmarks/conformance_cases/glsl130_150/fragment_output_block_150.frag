// GLSL 1.50 4.3.7 "Interface Blocks": it is illegal to have an output block in a fragment shader: invalid.
#version 150
out Result { vec4 color; };
void main() { color = vec4(1.0); }
