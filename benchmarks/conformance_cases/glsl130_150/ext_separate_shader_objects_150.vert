// GLSL 1.50 3.3 #extension require with GL_ARB_separate_shader_objects: a location on a vertex output: valid.
#version 150
#extension GL_ARB_separate_shader_objects : require
layout(location = 2) out vec4 tint;
void main() { tint = vec4(1.0); gl_Position = vec4(0.0); }
