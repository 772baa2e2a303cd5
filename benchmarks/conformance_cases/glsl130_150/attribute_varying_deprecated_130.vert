// GLSL 1.30 4.3 "Storage Qualifiers": attribute and varying are deprecated, still part of the language: valid.
#version 130
attribute vec4 position;
varying vec2 uv;
void main() { uv = position.xy; gl_Position = position; }
