// GLSL 1.10 §5.7 Structures and Fields: == and != operate on whole structures of the same type.
// Expected: pass.
#version 110
struct P {
    vec2 a;
    float b;
};
uniform P p;
uniform P q;
void main() {
    gl_FragColor = vec4(p == q ? 1.0 : 0.0);
}
