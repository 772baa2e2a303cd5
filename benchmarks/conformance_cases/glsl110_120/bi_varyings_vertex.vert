// GLSL 1.10 §7.6 Varying Variables: the vertex shader writes gl_FrontColor, gl_BackColor, gl_TexCoord[] and gl_FogFragCoord.
// Expected: pass.
#version 110
void main() {
    gl_FrontColor = gl_Color;
    gl_BackColor = vec4(1.0) - gl_Color;
    gl_TexCoord[0] = gl_MultiTexCoord0;
    gl_FogFragCoord = 1.0;
    gl_Position = gl_Vertex;
}
