// GLSL 1.40 4.3.5.1 "Uniform Blocks": sampler types are not allowed inside uniform blocks: invalid.
#version 140
uniform Textures { sampler2D tex; };
out vec4 color;
void main() { color = texture(tex, vec2(0.5)); }
