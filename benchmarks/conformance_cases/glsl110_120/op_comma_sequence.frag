// GLSL 1.10 §5.9 Expressions: the sequence operator evaluates left to right and yields the right-most expression.
// Expected: pass.
#version 110
void main() {
    float a = 0.0;
    float b = (a = 0.5, a * 2.0);
    gl_FragColor = vec4(a, b, 0.0, 1.0);
}
