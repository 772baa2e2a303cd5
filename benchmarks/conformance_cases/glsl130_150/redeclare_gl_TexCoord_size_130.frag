// GLSL 1.30 7.6 "Built-In Vertex Output and Fragment Input Variables": gl_TexCoord may be redeclared with a size: valid.
#version 130
in vec4 gl_TexCoord[2];
out vec4 color;
void main() { color = gl_TexCoord[1]; }
