// GLSL 1.10 §7.6 Varying Variables: the fragment shader reads gl_Color, gl_SecondaryColor, gl_TexCoord[] and gl_FogFragCoord.
// Expected: pass.
#version 110
void main() {
    gl_FragColor = gl_Color + gl_SecondaryColor + gl_TexCoord[0] * gl_FogFragCoord;
}
