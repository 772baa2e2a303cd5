// GLSL 1.30 4.3.7 "Interpolation": gl_Color may be redeclared with an interpolation qualifier: valid.
#version 130
flat in vec4 gl_Color;
out vec4 color;
void main() { color = gl_Color; }
