// GLSL 1.30 7.2 "Fragment Shader Special Variables": gl_ClipDistance is a fragment input: valid.
#version 130
in float gl_ClipDistance[2];
out vec4 color;
void main() { color = vec4(gl_ClipDistance[0], gl_ClipDistance[1], 0.0, 1.0); }
