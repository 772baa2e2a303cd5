// GLSL 1.10 §6.1 Function Definitions: functions with the same name and parameter types must have the same return type.
// Expected: fail.
#version 110
float f(float x);
vec2 f(float x) {
    return vec2(x);
}
void main() {
    gl_FragColor = vec4(f(1.0), 0.0, 1.0);
}
