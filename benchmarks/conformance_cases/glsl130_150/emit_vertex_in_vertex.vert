// GLSL 1.50 8.10 "Geometry Shader Functions": EmitVertex is only available in geometry shaders: invalid.
#version 150
void main() { gl_Position = vec4(0.0); EmitVertex(); }
