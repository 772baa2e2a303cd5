// GLSL 1.50 3.3 "Preprocessor": unless an extension says otherwise, extension directives must occur before any non-preprocessor tokens: invalid.
#version 150
out vec4 color;
#extension GL_ARB_explicit_attrib_location : enable
void main() { color = vec4(1.0); }
