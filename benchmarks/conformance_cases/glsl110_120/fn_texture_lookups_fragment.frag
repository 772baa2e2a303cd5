// GLSL 1.10 §8.7 Texture Lookup Functions: 1D, 2D, projective, 3D, cube and shadow lookups, with the optional bias in a fragment shader.
// Expected: pass.
#version 110
uniform sampler1D a;
uniform sampler2D b;
uniform sampler3D c;
uniform samplerCube d;
uniform sampler2DShadow e;
void main() {
    vec4 s = texture1D(a, 0.5) + texture2D(b, vec2(0.5), 1.0) + texture2DProj(b, vec3(0.5, 0.5, 1.0));
    s += texture3D(c, vec3(0.5)) + textureCube(d, vec3(1.0)) + shadow2D(e, vec3(0.5));
    gl_FragColor = s;
}
