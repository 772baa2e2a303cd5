// GLSL 1.10 §6.3 Iteration: the condition of while must be a Boolean; an int is not converted.
// Expected: fail.
#version 110
void main() {
    int n = 3;
    while (n) {
        n--;
    }
    gl_Position = vec4(float(n));
}
