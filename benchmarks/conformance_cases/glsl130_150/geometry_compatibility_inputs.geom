// GLSL 1.50 7.6 "Compatibility Profile Vertex and Fragment Interface" and 7.1.1: gl_in[].gl_FrontColor and gl_TexCoord in, gl_ClipVertex out: valid.
#version 150 compatibility
layout(points) in;
layout(points, max_vertices = 1) out;
out vec4 fcolor;
void main() { fcolor = gl_in[0].gl_FrontColor + gl_in[0].gl_TexCoord[0]; gl_ClipVertex = gl_in[0].gl_ClipVertex; gl_Position = gl_in[0].gl_Position; EmitVertex(); }
