// GLSL 1.30 3.3 #extension require with GL_ARB_sample_shading: gl_SampleID and gl_NumSamples: valid.
#version 130
#extension GL_ARB_sample_shading : require
out vec4 color;
void main() { color = vec4(float(gl_SampleID + gl_NumSamples)); }
