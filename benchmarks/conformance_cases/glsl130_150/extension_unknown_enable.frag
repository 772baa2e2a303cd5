// GLSL 1.50 3.3 "Preprocessor": enable only warns on the #extension if the extension is not supported: valid.
#version 150
#extension GL_SHADERLAB_no_such_extension : enable
out vec4 color;
void main() { color = vec4(1.0); }
