// GLSL 1.10 §4.1.3 Integers: an octal constant has only the digits 0-7; 09 is no integer constant.
// Expected: fail.
#version 110
void main() {
    int a = 09;
    gl_Position = vec4(float(a));
}
