// GLSL 1.10 §8.7 Texture Lookup Functions: texture2DProj with vec4, texture1DProj with vec2, shadow2DProj and shadow1D.
// Expected: pass.
#version 110
uniform sampler2D a;
uniform sampler1D b;
uniform sampler2DShadow c;
uniform sampler1DShadow d;
void main() {
    gl_FragColor = texture2DProj(a, vec4(0.5, 0.5, 0.0, 1.0)) + texture1DProj(b, vec2(0.5, 1.0))
        + shadow2DProj(c, vec4(0.5)) + shadow1D(d, vec3(0.5));
}
