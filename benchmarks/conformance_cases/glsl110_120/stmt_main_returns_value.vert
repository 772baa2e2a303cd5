// GLSL 1.10 §6.1 Function Definitions: main returns no value and must be declared as type void.
// Expected: fail.
#version 110
float main() {
    gl_Position = vec4(0.0);
    return 1.0;
}
