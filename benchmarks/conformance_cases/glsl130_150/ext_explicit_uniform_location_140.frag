// GLSL 1.40 3.3 #extension require with GL_ARB_explicit_uniform_location (and GL_ARB_explicit_attrib_location): a location on a uniform: valid.
#version 140
#extension GL_ARB_explicit_attrib_location : require
#extension GL_ARB_explicit_uniform_location : require
layout(location = 4) uniform vec4 tint;
out vec4 color;
void main() { color = tint; }
