// GLSL 1.30 3.3 #extension require with GL_AMD_conservative_depth: a layout on gl_FragDepth: valid.
#version 130
#extension GL_AMD_conservative_depth : require
layout(depth_less) out float gl_FragDepth;
void main() { gl_FragDepth = 0.25; }
