// GLSL 1.50 7.1 "Vertex and Geometry Shader Special Variables" and 4.1.9: a constant index sizes the array, at most gl_MaxClipDistances: invalid.
#version 150
void main() { gl_ClipDistance[gl_MaxClipDistances] = 1.0; gl_Position = vec4(0.0); }
