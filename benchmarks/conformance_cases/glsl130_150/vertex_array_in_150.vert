// GLSL 1.50 4.3.4 "Inputs": vertex inputs can form arrays: valid.
#version 150
in vec2 texCoord[4];
void main() { gl_Position = vec4(texCoord[0], texCoord[3]); }
