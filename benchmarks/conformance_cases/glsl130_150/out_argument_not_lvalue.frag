// GLSL 1.30 6.1.1 "Function Calling Conventions": an out argument must be an l-value: invalid.
#version 130
out vec4 color;
void set(out float x) { x = 1.0; }
void main() { set(2.0); color = vec4(1.0); }
