// GLSL 1.50 7.5.1 "Compatibility Profile State": built-in matrices in the compatibility profile: valid.
#version 150 compatibility
in vec4 p;
void main() { gl_Position = gl_ModelViewMatrix * p; gl_FrontColor = gl_Color; }
