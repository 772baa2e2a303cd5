// GLSL 1.50 3.3 #extension require with GL_ARB_shader_stencil_export: gl_FragStencilRefARB: valid.
#version 150
#extension GL_ARB_shader_stencil_export : require
void main() { gl_FragStencilRefARB = 3; }
