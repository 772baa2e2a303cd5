// GLSL 1.10 §6.1 Function Definitions: functions are overloaded by parameter types, may be declared several times and defined after use.
// Expected: pass.
#version 110
float f(float x);
float f(float x);
vec2 f(vec2 x) {
    return x * 2.0;
}
void main() {
    gl_Position = vec4(f(vec2(1.0)), f(1.0), 1.0);
}
float f(float x) {
    return x;
}
