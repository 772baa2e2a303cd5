#version 330 core
in vec3 p;
out vec3 vColor; // expect: SL104
void main() { // expect: SL304
    vColor = p;
}
