// GLSL 1.50 4.7 "Order of Qualification": invariant must come first: invalid.
#version 150
flat invariant out vec4 v;
void main() { v = vec4(1.0); gl_Position = v; }
