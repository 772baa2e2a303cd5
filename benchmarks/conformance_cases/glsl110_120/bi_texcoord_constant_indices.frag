// GLSL 1.10 §7.6 Varying Variables: gl_TexCoord[] is declared without a size (at most gl_MaxTextureCoords); constant indices need no declared size.
// Expected: pass.
#version 110
void main() {
    gl_FragColor = gl_TexCoord[0] + gl_TexCoord[1];
}
