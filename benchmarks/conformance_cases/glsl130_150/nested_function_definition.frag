// GLSL 1.30 6.1 "Function Definitions": functions are defined at global scope (grammar: function_definition is an external_declaration): invalid.
#version 130
out vec4 color;
void main() { float inner() { return 1.0; } color = vec4(1.0); }
