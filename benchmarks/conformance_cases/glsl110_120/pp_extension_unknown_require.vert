// GLSL 1.10 §3.3 Preprocessor: require gives an error if the extension is not supported (no extension has this name).
// Expected: fail.
#version 110
#extension GL_SHADERLAB_no_such_extension : require
void main() {
    gl_Position = vec4(0.0);
}
