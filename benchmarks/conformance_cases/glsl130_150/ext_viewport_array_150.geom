// GLSL 1.50 3.3 #extension require with GL_ARB_viewport_array: gl_ViewportIndex in a geometry shader: valid.
#version 150
#extension GL_ARB_viewport_array : require
layout(points) in;
layout(points, max_vertices = 1) out;
void main() { gl_ViewportIndex = 1; gl_Position = gl_in[0].gl_Position; EmitVertex(); }
