// GLSL 1.30 6.4 "Jumps": a function returning a value must return one of its type: invalid.
#version 130
out vec4 color;
float one() { return; }
void main() { color = vec4(one()); }
