// GLSL 1.30 3.3 "Preprocessor": warn only warns on the #extension if the extension is not supported: valid.
#version 130
#extension GL_SHADERLAB_no_such_extension : warn
out vec4 color;
void main() { color = vec4(1.0); }
