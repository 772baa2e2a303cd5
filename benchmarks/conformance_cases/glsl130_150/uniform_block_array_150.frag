// GLSL 1.50 4.3.7 "Interface Blocks": a uniform block array indexed by a constant: valid.
#version 150
uniform Transform { mat4 ModelViewMatrix; float Deformation; } transforms[4];
out vec4 color;
void main() { color = transforms[2].ModelViewMatrix[0] * transforms[3].Deformation; }
