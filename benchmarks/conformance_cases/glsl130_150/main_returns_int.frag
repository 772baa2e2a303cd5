// GLSL 1.30 6.1 "Function Definitions": main must be declared as type void: invalid.
#version 130
out vec4 color;
int main() { color = vec4(1.0); return 0; }
