#version 440 core
layout(location = 3, component = 0) flat in int a;
layout(location = 3, component = 1) flat in ivec2 b;
layout(location = 4) in vec4 other;
out vec4 c;
void main() {
    c = other + vec4(float(a), vec2(b), 0.0);
}
