// GLSL 1.10 §6.1 Function Definitions: if names and argument types match, the return type and parameter qualifiers must also match.
// Expected: fail.
#version 110
void set(in float x);
void set(out float x) {
    x = 1.0;
}
void main() {
    float y;
    set(y);
    gl_FragColor = vec4(y);
}
