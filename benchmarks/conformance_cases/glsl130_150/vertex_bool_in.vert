// GLSL 1.30 4.3.4 "Inputs": vertex inputs can only be float, integer, vector or matrix types (no bool): invalid.
#version 130
in bool b;
void main() { gl_Position = vec4(b ? 1.0 : 0.0); }
