// GLSL 1.50 3.3 #extension require with GL_ARB_fragment_layer_viewport: gl_Layer as a fragment input: valid.
#version 150
#extension GL_ARB_fragment_layer_viewport : require
out vec4 color;
void main() { color = vec4(float(gl_Layer)); }
