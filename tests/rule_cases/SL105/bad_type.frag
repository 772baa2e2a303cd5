#version 440 core
layout(location = 1, component = 0) flat in float a;
layout(location = 1, component = 1) flat in int b; // expect: SL105
out vec4 c;
void main() {
    c = vec4(a, float(b), 0.0, 1.0);
}
