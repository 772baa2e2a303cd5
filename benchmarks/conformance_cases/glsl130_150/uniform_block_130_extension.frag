// GLSL 1.40 4.3.5.1 "Uniform Blocks" as brought to 1.30 by #extension GL_ARB_uniform_buffer_object : require (3.3): valid.
#version 130
#extension GL_ARB_uniform_buffer_object : require
layout(std140) uniform Params { float k; };
out vec4 color;
void main() { color = vec4(k); }
