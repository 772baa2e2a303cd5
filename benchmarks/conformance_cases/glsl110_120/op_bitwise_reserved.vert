// GLSL 1.10 §5.9 Expressions: the operators &, |, ^, ~, << and >> are reserved for future use.
// Expected: fail.
#version 110
uniform int n;
void main() {
    int r = (n & 3) << 1;
    gl_Position = vec4(float(r));
}
