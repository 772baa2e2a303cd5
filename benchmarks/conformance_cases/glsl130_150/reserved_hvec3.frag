// GLSL 1.40 3.6 "Keywords": hvec3 is reserved; using it is an error: invalid.
#version 140
out vec4 color;
void main() { hvec3 h; color = vec4(1.0); }
