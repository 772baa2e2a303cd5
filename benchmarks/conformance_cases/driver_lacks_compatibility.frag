#version 330 compatibility
out vec4 c;
void main() {
    c = vec4(1.0);
}
