// GLSL 1.30 6.2 "Selection": switch on a scalar integer with fall-through and default: valid.
#version 130
uniform int mode;
out vec4 color;
void main() {
    float v = 0.0;
    switch (mode) {
    case 0:
    case 1: v = 0.5; break;
    case -2: v = 0.25;
    default: v += 1.0;
    }
    color = vec4(v);
}
