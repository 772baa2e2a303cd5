#version 440 core
layout(location = 1, component = 0) flat in uint a;
layout(location = 1, component = 2) sample flat in uvec2 b; // expect: SL105
out vec4 c;
void main() {
    c = vec4(float(a), vec2(b), 1.0);
}
