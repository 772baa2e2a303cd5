// GLSL 1.30 7.1 "Vertex Shader Special Variables": the size of gl_ClipDistance can be at most gl_MaxClipDistances: invalid.
#version 130
out float gl_ClipDistance[gl_MaxClipDistances + 1];
void main() { gl_ClipDistance[0] = 1.0; gl_Position = vec4(0.0); }
