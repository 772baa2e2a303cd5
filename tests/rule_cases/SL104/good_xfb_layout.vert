#version 440 core
// Captured by transform feedback, as the xfb layout says.
uniform mat4 mvp;
in vec3 p;
layout(xfb_buffer = 0, xfb_offset = 0) out vec3 worldPosition;
out vec3 color;
void main() {
    worldPosition = p;
    color = p;
    gl_Position = mvp * vec4(p, 1.0);
}
