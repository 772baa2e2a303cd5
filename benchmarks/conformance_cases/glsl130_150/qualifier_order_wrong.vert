// GLSL 1.30 4.7 "Order of Qualification": the interpolation qualifier must precede the storage qualifier: invalid.
#version 130
out flat vec4 v;
void main() { v = vec4(1.0); gl_Position = v; }
