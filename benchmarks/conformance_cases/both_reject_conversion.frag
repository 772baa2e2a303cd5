#version 330 core
out vec4 c;
void main() {
    int i = 1.0;
    c = vec4(1.0);
}
