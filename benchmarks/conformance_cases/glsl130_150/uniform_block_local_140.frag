// GLSL 1.40 4.3.5.1 "Uniform Blocks": blocks group declarations at global scope: invalid.
#version 140
out vec4 color;
void main() { uniform Params { float k; }; color = vec4(1.0); }
