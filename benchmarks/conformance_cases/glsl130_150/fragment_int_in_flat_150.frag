// GLSL 1.50 4.3.4 "Inputs": a flat integer fragment input: valid.
#version 150
flat in uvec3 id;
out vec4 color;
void main() { color = vec4(vec3(id), 1.0); }
