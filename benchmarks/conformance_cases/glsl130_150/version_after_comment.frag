// GLSL 1.30 3.3 "Preprocessor": #version must come before anything else except comments and white space: valid.
/* a comment may precede #version */
#version 130
out vec4 color;
void main() { color = vec4(1.0); }
