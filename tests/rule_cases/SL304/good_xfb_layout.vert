#version 440 core
// Captured outputs say so with xfb layouts.
in vec3 p;
layout(xfb_buffer = 0, xfb_offset = 0) out vec3 captured;
void main() {
    captured = p * 2.0;
}
