// GLSL 1.40 3.3 "Preprocessor" (#extension require) with GL_ARB_explicit_attrib_location: location on a fragment output: valid.
#version 140
#extension GL_ARB_explicit_attrib_location : require
layout(location = 0) out vec4 color;
void main() { color = vec4(1.0); }
