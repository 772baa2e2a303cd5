// GLSL 1.50 3.3 #extension require with GL_ARB_sample_shading: gl_SampleID, gl_SamplePosition: valid.
#version 150
#extension GL_ARB_sample_shading : require
out vec4 color;
void main() { color = vec4(gl_SamplePosition, float(gl_SampleID), 1.0); }
