// GLSL 1.30 4.3.6 "Outputs": a flat integer vertex output: valid.
#version 130
flat out ivec2 id;
void main() { id = ivec2(1); gl_Position = vec4(0.0); }
