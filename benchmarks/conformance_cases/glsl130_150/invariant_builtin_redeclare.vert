// GLSL 1.30 4.6.1 "The Invariant Qualifier": invariant may redeclare a built-in output: valid.
#version 130
invariant gl_Position;
in vec4 p;
void main() { gl_Position = p; }
