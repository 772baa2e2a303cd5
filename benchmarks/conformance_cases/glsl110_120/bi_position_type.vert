// GLSL 1.10 §7.1 Vertex Shader Special Variables: gl_Position is a vec4; a vec3 is not assigned to it without a constructor (5.8).
// Expected: fail.
#version 110
void main() {
    gl_Position = vec3(0.0);
}
