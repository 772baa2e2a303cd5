// GLSL 1.10 §6.1 Function Definitions: function definitions are at global scope (the grammar's external_declaration); a function cannot be defined inside another.
// Expected: fail.
#version 110
void main() {
    float f(float x) {
        return x;
    }
    gl_FragColor = vec4(f(1.0));
}
