// GLSL 1.20 §6.1 Function Definitions: a function call matches a declaration after implicit conversions of its arguments (4.1.10): sin(1).
// Expected: pass.
#version 120
void main() {
    gl_FragColor = vec4(sin(1), cos(0), 0.0, 1.0);
}
