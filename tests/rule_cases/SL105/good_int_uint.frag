#version 450
// int and uint are both 32-bit integers: they may share a location.
layout(location = 0, component = 0) flat in uint u;
layout(location = 0, component = 1) flat in int i;
out vec4 c;
void main() {
    c = vec4(float(u), float(i), 0.0, 1.0);
}
