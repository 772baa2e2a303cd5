// GLSL 1.40 4.1.7 "Samplers" and 8.7: sampler2DRect and samplerBuffer are types of 1.40: valid.
#version 140
uniform sampler2DRect r;
uniform isamplerBuffer b;
out vec4 color;
void main() { color = texture(r, vec2(3.0)) + vec4(texelFetch(b, 7)) + vec4(float(textureSize(b))); }
