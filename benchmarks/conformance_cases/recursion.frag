#version 330 core
out vec4 c;
float f(float x);
float f(float x) { return x < 1.0 ? x : f(x - 1.0); }
void main() {
    c = vec4(f(2.0));
}
