// GLSL 1.50 3.3 #extension require with GL_ARB_gpu_shader5: layout(invocations) and gl_InvocationID: valid.
#version 150
#extension GL_ARB_gpu_shader5 : require
layout(triangles, invocations = 2) in;
layout(triangle_strip, max_vertices = 3) out;
void main() { for (int i = 0; i < 3; i++) { gl_Position = gl_in[i].gl_Position + vec4(float(gl_InvocationID)); EmitVertex(); } }
