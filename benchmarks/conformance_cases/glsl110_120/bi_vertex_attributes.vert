// GLSL 1.10 §7.3 Vertex Shader Built-In Attributes: gl_Vertex, gl_Normal, gl_Color, gl_MultiTexCoord0 and gl_FogCoord.
// Expected: pass.
#version 110
varying vec4 c;
void main() {
    c = gl_Color + vec4(gl_Normal, gl_FogCoord) + gl_MultiTexCoord0 + gl_SecondaryColor;
    gl_Position = gl_Vertex;
}
