// GLSL 1.40 4.3.5.1 "Uniform Blocks": initializers are not allowed on block members: invalid.
#version 140
uniform Params { float k = 1.0; };
out vec4 color;
void main() { color = vec4(k); }
