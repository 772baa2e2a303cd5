// GLSL 1.10 §7.2 Fragment Shader Special Variables: gl_FragData[n] writes the data of buffer n; its size is gl_MaxDrawBuffers (7.4).
// Expected: pass.
#version 110
void main() {
    gl_FragData[0] = vec4(1.0);
    gl_FragData[gl_MaxDrawBuffers - 1] = vec4(0.5);
}
