// GLSL 1.50 3.7 "Identifiers": identifiers starting with gl_ may not be declared as a function: invalid.
#version 150
out vec4 color;
float gl_helper() { return 1.0; }
void main() { color = vec4(gl_helper()); }
