// GLSL 1.30 4.1.3 "Integers": a literal with the suffix u has type uint: valid.
#version 130
out vec4 color;
void main() { uint u = 3u; uint h = 0xFFFFFFFFu; color = vec4(float(u + h)); }
