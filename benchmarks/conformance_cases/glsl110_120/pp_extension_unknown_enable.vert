// GLSL 1.10 §3.3 Preprocessor: enable only warns if the extension is not supported.
// Expected: pass.
#version 110
#extension GL_SHADERLAB_no_such_extension : enable
void main() {
    gl_Position = vec4(0.0);
}
