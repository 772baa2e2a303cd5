// GLSL 1.30 4.3.6 "Outputs": there is no inout storage qualifier at global scope: invalid.
#version 130
inout vec4 color;
void main() { color = vec4(1.0); }
