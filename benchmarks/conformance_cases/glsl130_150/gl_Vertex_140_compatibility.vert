// GLSL 1.40 7.3 "Vertex Shader Built-In Inputs": with #extension GL_ARB_compatibility the built-in inputs are declared: valid.
#version 140
#extension GL_ARB_compatibility : require
void main() { gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex; }
