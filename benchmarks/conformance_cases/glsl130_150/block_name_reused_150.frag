// GLSL 1.50 4.3.7 "Interface Blocks": it is an error to use a block name at global scope for anything other than as a block name: invalid.
#version 150
uniform Params { float k; };
float Params;
out vec4 color;
void main() { color = vec4(k); }
