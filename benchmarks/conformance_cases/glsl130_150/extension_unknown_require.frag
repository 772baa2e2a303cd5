// GLSL 1.30 3.3 "Preprocessor": require gives an error if the extension is not supported: invalid.
#version 130
#extension GL_SHADERLAB_no_such_extension : require
out vec4 color;
void main() { color = vec4(1.0); }
