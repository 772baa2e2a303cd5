#version 410 core
in float Transp;
out vec4 color;
void main() {
    color = vec4(1.0, 1.0, 1.0, Transp);
}
