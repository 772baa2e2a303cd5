// GLSL 1.30 5.9 "Expressions": % takes an integer vector and an integer scalar: valid.
#version 130
uniform ivec2 v;
out vec4 color;
void main() { ivec2 r = v % 3; color = vec4(vec2(r), 0.0, 1.0); }
