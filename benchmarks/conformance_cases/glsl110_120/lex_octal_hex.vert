// GLSL 1.10 §4.1.3 Integers: integer constants may be decimal, octal (leading 0) or hexadecimal (0x).
// Expected: pass.
#version 110
void main() {
    int a = 017;
    int b = 0x1F;
    int c = 0XaB;
    gl_Position = vec4(float(a + b + c));
}
