// GLSL 1.50 3.3 "Preprocessor" (#extension require) with GL_ARB_explicit_attrib_location: location on a vertex input: valid.
#version 150
#extension GL_ARB_explicit_attrib_location : require
layout(location = 3) in vec4 position;
void main() { gl_Position = position; }
