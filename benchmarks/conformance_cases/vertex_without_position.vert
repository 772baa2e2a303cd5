#version 330 core
in vec3 p;
out vec3 q;
void main() {
    q = p;
}
