// GLSL 1.10 §4.2 Scoping: a nested scope can override an outer scope's declaration of a name.
// Expected: pass.
#version 110
float x = 1.0;
void main() {
    float x = 2.0;
    {
        vec2 x = vec2(3.0);
        gl_FragColor = vec4(x, 0.0, 1.0);
    }
}
