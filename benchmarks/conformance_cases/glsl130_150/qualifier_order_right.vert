// GLSL 1.50 4.7 "Order of Qualification": invariant, interpolation, storage, precision: valid.
#version 150
invariant flat out highp vec4 v;
void main() { v = vec4(1.0); gl_Position = v; }
