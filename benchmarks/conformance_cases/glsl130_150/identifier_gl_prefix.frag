// GLSL 1.30 3.7 "Identifiers": identifiers starting with gl_ may not be declared as a variable: invalid.
#version 130
out vec4 color;
void main() { float gl_mine = 1.0; color = vec4(gl_mine); }
