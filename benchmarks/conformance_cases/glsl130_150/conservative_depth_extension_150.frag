// GLSL 1.50 3.3 #extension require with GL_ARB_conservative_depth: a layout on gl_FragDepth: valid.
#version 150
#extension GL_ARB_conservative_depth : require
layout(depth_greater) out float gl_FragDepth;
void main() { gl_FragDepth = 0.75; }
