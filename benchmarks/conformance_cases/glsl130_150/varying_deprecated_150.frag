// GLSL 1.50 4.3.4 "Inputs": fragment inputs may be declared with the deprecated varying: valid.
#version 150
varying vec2 uv;
out vec4 color;
void main() { color = vec4(uv, 0.0, 1.0); }
