// GLSL 1.30 6.4 "Jumps": discard is only allowed within fragment shaders: invalid.
#version 130
in vec4 p;
void main() { if (p.x > 0.0) discard; gl_Position = p; }
