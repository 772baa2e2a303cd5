// GLSL 1.40 1.2 "Changes": ftransform() is removed (only with ARB_compatibility): invalid.
#version 140
void main() { gl_Position = ftransform(); }
