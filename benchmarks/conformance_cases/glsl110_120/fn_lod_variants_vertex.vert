// GLSL 1.10 §8.7 Texture Lookup Functions: the projective and 1D, 3D and shadow Lod lookups in a vertex shader.
// Expected: pass.
#version 110
uniform sampler1D a;
uniform sampler2D b;
uniform sampler3D c;
uniform sampler2DShadow d;
void main() {
    gl_Position = texture1DLod(a, 0.5, 0.0) + texture2DProjLod(b, vec3(0.5, 0.5, 1.0), 0.0)
        + texture3DLod(c, vec3(0.5), 0.0) + shadow2DLod(d, vec3(0.5), 0.0);
}
