// GLSL 1.50 4.3.6 "Outputs": it is an error to use centroid out in a fragment shader: invalid.
#version 150
centroid out vec4 color;
void main() { color = vec4(1.0); }
