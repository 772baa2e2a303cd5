#version 300 es
out highp vec4 color;
void main() {
    color = vec4(0.0);
}
