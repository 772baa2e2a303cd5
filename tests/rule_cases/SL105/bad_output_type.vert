#version 440 core
in vec4 p;
layout(location = 2, component = 0) out vec2 uv;
layout(location = 2, component = 2) flat out ivec2 id; // expect: SL105
void main() {
    uv = p.xy;
    id = ivec2(p.zw);
    gl_Position = p;
}
