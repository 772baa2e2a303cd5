// GLSL 1.50 7.4 "Built-In Constants": built-in constants are constant expressions: valid.
#version 150
float clip[gl_MaxClipDistances];
int limits[gl_MaxGeometryOutputVertices];
out vec4 color;
void main() { clip[0] = float(gl_MaxDrawBuffers); limits[0] = gl_MaxGeometryVaryingComponents; color = vec4(clip[0] + float(limits[0])); }
