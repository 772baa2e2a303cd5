#version 330 core
// Linked with nothing: it may feed a geometry stage or transform feedback.
in vec3 p;
out vec3 vColor;
void main() {
    vColor = p;
}
