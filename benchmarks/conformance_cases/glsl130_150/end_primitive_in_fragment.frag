// GLSL 1.50 8.10 "Geometry Shader Functions": EndPrimitive is only available in geometry shaders: invalid.
#version 150
out vec4 color;
void main() { color = vec4(1.0); EndPrimitive(); }
