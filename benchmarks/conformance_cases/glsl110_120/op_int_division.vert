// GLSL 1.10 §5.9 Expressions: / on two integers is an integer division; unary minus and ++ work on ints.
// Expected: pass.
#version 110
void main() {
    int a = 7 / 2;
    int b = -a;
    b++;
    gl_Position = vec4(float(a), float(b), 0.0, 1.0);
}
