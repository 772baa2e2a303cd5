// GLSL 1.30 8.7 "Texture Lookup Functions": texture, textureLod, texelFetch, textureSize, textureGrad, textureProj on the new samplers: valid.
#version 130
uniform sampler2D s2;
uniform isampler2DArray sa;
uniform usampler3D s3;
uniform samplerCubeShadow sc;
out vec4 color;
void main() {
    vec4 a = texture(s2, vec2(0.5)) + textureLod(s2, vec2(0.5), 1.0) + textureGrad(s2, vec2(0.5), vec2(0.1), vec2(0.1)) + textureProj(s2, vec3(0.5, 0.5, 1.0));
    ivec4 b = texelFetch(sa, ivec3(0), 0);
    uvec4 c = texture(s3, vec3(0.5));
    float d = texture(sc, vec4(0.0, 0.0, 1.0, 0.5));
    ivec2 size = textureSize(s2, 0);
    color = a + vec4(b) + vec4(c) + vec4(d + float(size.x));
}
