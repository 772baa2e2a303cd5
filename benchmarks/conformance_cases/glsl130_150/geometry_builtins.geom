// GLSL 1.50 7.1 "Vertex and Geometry Shader Special Variables": gl_PrimitiveIDIn in, gl_PrimitiveID and gl_Layer out, gl_in[].gl_PointSize, gl_ClipDistance: valid.
#version 150
layout(points) in;
layout(points, max_vertices = 1) out;
void main() { gl_PrimitiveID = gl_PrimitiveIDIn; gl_Layer = 2; gl_PointSize = gl_in[0].gl_PointSize; gl_ClipDistance[0] = gl_in[0].gl_ClipDistance[0]; gl_Position = gl_in[0].gl_Position; EmitVertex(); EndPrimitive(); }
