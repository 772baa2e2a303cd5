#version 300 es
// Transform feedback only: no gl_Position, and GL ES's empty fragment stage takes nothing.
in highp vec3 iPosition;
out highp vec3 position;
void main() {
    position = iPosition * 0.5;
}
