#version 440 core
layout(location = 1, component = 0) in smooth float a;
layout(location = 1, component = 2) in flat float b; // expect: SL105
out vec4 c;
void main() {
    c = vec4(a, b, 0.0, 1.0);
}
