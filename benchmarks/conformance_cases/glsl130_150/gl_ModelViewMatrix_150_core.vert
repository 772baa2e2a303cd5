// GLSL 1.50 7.5.1 "Compatibility Profile State": the built-in matrices are compatibility-profile state, absent from core (the default profile): invalid.
#version 150
in vec4 p;
void main() { gl_Position = gl_ModelViewMatrix * p; }
