// GLSL 1.20 §6.1 Function Definitions: a shader can redefine built-in functions.
// Expected: pass.
#version 120
vec4 ftransform() {
    return gl_ModelViewProjectionMatrix * gl_Vertex;
}
void main() {
    gl_Position = ftransform();
}
