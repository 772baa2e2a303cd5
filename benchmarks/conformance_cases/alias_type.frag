#version 440 core
layout(location = 1, component = 0) in float a;
layout(location = 1, component = 1) flat in int b;
out vec4 c;
void main() {
    c = vec4(a, float(b), 0.0, 1.0);
}
