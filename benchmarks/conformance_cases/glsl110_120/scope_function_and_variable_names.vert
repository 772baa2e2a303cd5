// GLSL 1.10 §4.2 Scoping: function names have their own name space, identifiable by context.
// Expected: pass.
#version 110
float scale(float x) {
    return x * 2.0;
}
void main() {
    float scale = scale(1.0);
    gl_Position = vec4(scale);
}
