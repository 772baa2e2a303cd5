// GLSL 1.10 §7.6 Varying Variables: gl_TexCoord written with constant indices, gl_FrontSecondaryColor and gl_BackSecondaryColor (no #version: version 110, 3.3).
// Expected: pass.
void main() {
    gl_TexCoord[0] = gl_MultiTexCoord0;
    gl_TexCoord[1] = gl_MultiTexCoord1;
    gl_FrontSecondaryColor = gl_SecondaryColor;
    gl_BackSecondaryColor = gl_SecondaryColor;
    gl_Position = ftransform();
}
