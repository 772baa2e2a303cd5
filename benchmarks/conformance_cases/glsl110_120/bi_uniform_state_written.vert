// GLSL 1.10 §7.5 Built-In Uniform State: built-in uniform state is uniform, and uniforms are read-only (4.3.5).
// Expected: fail.
#version 110
void main() {
    gl_ModelViewMatrix = mat4(1.0);
    gl_Position = gl_Vertex;
}
