// GLSL 1.50 7.6 "Compatibility Profile Vertex and Fragment Interface": gl_Color and gl_TexCoord in the compatibility profile: valid.
#version 150 compatibility
void main() { gl_FragColor = gl_Color * gl_TexCoord[0]; }
