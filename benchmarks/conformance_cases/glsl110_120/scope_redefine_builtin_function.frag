// GLSL 1.10 §6.1 Function Definitions: a shader can redefine built-in functions.
// Expected: pass.
#version 110
float sin(float x) {
    return x;
}
void main() {
    gl_FragColor = vec4(sin(0.5));
}
