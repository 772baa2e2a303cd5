// GLSL 1.10 §6.1 Function Definitions: main returns no value; return with an expression in a void function is an error.
// Expected: fail.
#version 110
void main() {
    gl_FragColor = vec4(1.0);
    return 0;
}
