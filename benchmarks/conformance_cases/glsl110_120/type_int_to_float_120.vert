// GLSL 1.20 §4.1.10 Implicit Conversions: int converts implicitly to float in an initializer.
// Expected: pass.
#version 120
void main() {
    float x = 2;
    gl_Position = vec4(x);
}
