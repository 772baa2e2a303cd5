// GLSL 1.10 §7.2 Fragment Shader Special Variables: gl_FragData alone, with the optional texture bias (no #version: version 110, 3.3).
// Expected: pass.
uniform sampler2D tex;
void main() {
    gl_FragData[0] = texture2D(tex, gl_TexCoord[0].xy, 0.5);
    gl_FragData[1] = gl_Color;
}
