// GLSL 1.30 6.2 "Selection": switch-statement-list is optional (1.2.x changes: switch statements can be empty): valid.
#version 130
uniform int mode;
out vec4 color;
void main() { switch (mode) { } color = vec4(1.0); }
