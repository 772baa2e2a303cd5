// GLSL 1.50 7.2 "Fragment Shader Special Variables": a shader writing gl_FragColor may not write a user-declared output: invalid.
#version 150
out vec4 color;
void main() { gl_FragColor = vec4(1.0); color = vec4(0.0); }
