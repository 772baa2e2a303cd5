// GLSL 1.10 §8.7 Texture Lookup Functions: texture2DLod is a vertex shader built-in (no #version: version 110, 3.3).
// Expected: pass.
uniform sampler2D heights;
void main() {
    vec4 p = gl_Vertex;
    p.y += texture2DLod(heights, gl_MultiTexCoord0.st, 0.0).r;
    gl_Position = gl_ModelViewProjectionMatrix * p;
}
